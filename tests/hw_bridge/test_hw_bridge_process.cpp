// The full hardware stack as real processes on this host, over the user-space UDP CAN transport
// (same can_frame structs as SocketCAN): motor_emulator (MuJoCo physics behind MIT motors) +
// hw_bridge (MotorBus) + a controller, all lockstep, so the runs are deterministic.
//  - the arm holds its pose for 3.5 s with the steady-state error gravity / kp predicts, the
//  bridge's
//    joint readings (through gear 6/1/100, reversed directions and an offset) match the emulator's
//    true joint state, and SIGTERM of the bridge sends exit-motor-mode to every motor;
//  - the emulator going silent puts every motor in damping within 5 ticks (5 ms of robot time),
//    SENSORS reports MODE_FAULT and PROCESS_STATUS names the fault;
//  - a NaN command is rejected and counted, the previous command stays; an e-stop damps every
//    motor (MODE_ESTOP) until released.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "../runtime/test_helpers.hpp"
#include "hw_stack.hpp"
#include "rpc/auth/typed.hpp"
#include "rpc/estop_t.hpp"
#include "rpc/model/data.hpp"
#include "rpc/model/dynamics.hpp"
#include "rpc/model/model.hpp"

namespace {

using rpc::test::HwStack;
const std::string kRoot = RPC_SOURCE_DIR;

Eigen::VectorXd mean_q(const std::map<int64_t, rpc::sensors_t>& m, int64_t from, int64_t to,
                       int* count) {
  Eigen::VectorXd sum;
  *count = 0;
  for (auto it = m.lower_bound(from); it != m.end() && it->first <= to; ++it) {
    const Eigen::VectorXd q =
        Eigen::Map<const Eigen::VectorXd>(it->second.q.data(), it->second.q.size());
    if (*count == 0) sum = Eigen::VectorXd::Zero(q.size());
    sum += q;
    ++*count;
  }
  return *count > 0 ? Eigen::VectorXd(sum / *count) : sum;
}

bool exited_ok(int st) { return st != -1 && WIFEXITED(st) && WEXITSTATUS(st) == 0; }

// Hardware launches authenticate their commands: a key of the test's own (RPC_AUTH_KEY, which the
// supervisor prefers to ~/.config/rpc/auth.key).
void use_test_key() {
  const std::string key = testing::TempDir() + "/hw_launch_" + std::to_string(::getpid()) + ".key";
  std::ofstream(key, std::ios::binary) << std::string(32, 'q');
  ::chmod(key.c_str(), 0600);
  ::setenv("RPC_AUTH_KEY", key.c_str(), 1);
}

}  // namespace

TEST(HwBridgeProcess, ArmHoldsPoseWithGravitySagAndExitsMotorModeOnSigterm) {
  const double kp = 300.0;
  HwStack s("arm", 41);
  ASSERT_GT(s.status.count("hw_bridge"), 0u) << "hw_bridge did not start";
  s.start_pd_hold({"--kp", "300", "--kd", "5", "--exit-after-ticks", "3500"});
  const int pd = s.spin_until_exit(s.pd_hold, 120.0);
  s.spin_until([&] { return s.truth.count(3500) > 0 && s.sensors.count(3500) > 0; }, 5.0);
  ASSERT_TRUE(exited_ok(pd)) << "pd_hold missed ticks or did not finish";
  s.pd_hold = -1;
  ASSERT_TRUE(exited_ok(s.stop_bridge())) << "hw_bridge must stop cleanly on SIGTERM";
  s.spin_until([] { return false; }, 0.3);
  const auto report = s.stop_emulator();
  ASSERT_FALSE(s.commands.empty());
  ASSERT_TRUE(s.sensors_mono_us.count(1) && s.sensors_mono_us.count(3500));
  std::printf(
      "  lockstep real-time factor (arm, 8 motors): %.2f\n",
      3.499 / (1e-6 * static_cast<double>(s.sensors_mono_us.at(3500) - s.sensors_mono_us.at(1))));

  // Gravity / kp: at rest kp (q_des - q) = g(q) for every joint (qd = 0, tau_ff = 0).
  const auto model = rpc::model::Model::from_urdf(kRoot + "/config/robots/arm/arm.urdf",
                                                  rpc::model::BaseType::kFixed);
  rpc::model::Data data(model);
  const Eigen::VectorXd q_des = Eigen::Map<const Eigen::VectorXd>(s.commands.front().q_des.data(),
                                                                  s.commands.front().q_des.size());
  int n_truth = 0, n_bridge = 0;
  const Eigen::VectorXd q_true = mean_q(s.truth, 3000, 3500, &n_truth);
  const Eigen::VectorXd q_bridge = mean_q(s.sensors, 3000, 3500, &n_bridge);
  ASSERT_GT(n_truth, 400);
  ASSERT_GT(n_bridge, 400);
  const Eigen::VectorXd g = rpc::model::generalized_gravity(model, data, q_true);
  const Eigen::VectorXd err = q_des - q_true, predicted = g / kp;
  double max_predicted = 0.0;
  for (int j = 0; j < model.nv(); ++j) {
    std::printf("  %-13s q_des %+.5f  q %+.5f  error %+.6f  g/kp %+.6f  bridge-truth %+.2e\n",
                model.joints()[static_cast<std::size_t>(j)].name.c_str(), q_des[j], q_true[j],
                err[j], predicted[j], q_bridge[j] - q_true[j]);
    EXPECT_NEAR(err[j], predicted[j], 0.05 * std::abs(predicted[j]) + 2e-3)
        << model.joints()[static_cast<std::size_t>(j)].name;
    EXPECT_NEAR(q_bridge[j], q_true[j], 2e-3)
        << "joint <-> motor map of " << model.joints()[static_cast<std::size_t>(j)].name;
    max_predicted = std::max(max_predicted, std::abs(predicted[j]));
  }
  EXPECT_GT(max_predicted, 0.02) << "the pose must load the joints, or the check proves nothing";
  for (const auto& [seq, m] : s.sensors) {
    if (seq > 5 && seq <= 3500) {
      ASSERT_EQ(m.bridge_mode, +rpc::sensors_t::MODE_NORMAL) << "seq " << seq;
    }
  }
  // SIGTERM: exit motor mode reached every motor.
  ASSERT_FALSE(report.empty()) << "no emulator report";
  std::printf("  emulator: %lld ticks, exit-motor-mode frames %lld on %lld/%lld motors\n",
              report.at("rounds"), report.at("exit_motor_mode_frames"),
              report.at("exit_motor_mode_motors"), report.at("motors"));
  EXPECT_EQ(report.at("exit_motor_mode_motors"), report.at("motors"));
  EXPECT_EQ(report.at("motors"), 8);
  EXPECT_GE(report.at("exit_motor_mode_frames"), 8);
}

TEST(HwBridgeProcess, SilentEmulatorPutsEveryMotorInDampingWithin5Ticks) {
  HwStack s("arm", 42, {"--silent-after", "1.0"});
  ASSERT_GT(s.status.count("hw_bridge"), 0u);
  s.start_pd_hold({"--kp", "300", "--kd", "5"});
  auto fault_seen = [&] {
    for (auto it = s.sensors.rbegin(); it != s.sensors.rend(); ++it) {
      if (it->second.bridge_mode == rpc::sensors_t::MODE_FAULT) return true;
    }
    return false;
  };
  auto error_named = [&] {
    for (const auto& e : s.bridge_errors) {
      if (e.find("silent") != std::string::npos) return true;
    }
    return false;
  };
  ASSERT_TRUE(s.spin_until([&] { return fault_seen() && error_named(); }, 60.0))
      << "no MODE_FAULT with a 'silent' error in PROCESS_STATUS";
  int64_t first_fault = -1;
  for (const auto& [seq, m] : s.sensors) {
    if (m.bridge_mode == rpc::sensors_t::MODE_FAULT) {
      first_fault = seq;
      break;
    }
  }
  for (const auto& e : s.bridge_errors) std::printf("  hw_bridge last_error: %s\n", e.c_str());
  ::kill(s.pd_hold, SIGTERM);
  rpc::test::wait_for(s.pd_hold, 5.0);
  s.pd_hold = -1;
  ASSERT_TRUE(exited_ok(s.stop_bridge()));
  const auto report = s.stop_emulator();
  ASSERT_FALSE(report.empty());
  std::printf(
      "  silent from emulator tick %lld; every motor damping at tick %lld (%lld ticks); SENSORS "
      "MODE_FAULT from seq %lld\n",
      report.at("silent_from_round"), report.at("all_damping_round"),
      report.at("damping_latency_ticks"), static_cast<long long>(first_fault));
  EXPECT_GE(report.at("silent_from_round"), 1000);
  EXPECT_GE(report.at("damping_latency_ticks"), 1);
  EXPECT_LE(report.at("damping_latency_ticks"), 5)
      << "damping must follow silence within 5 ms of robot time";
  EXPECT_LE(first_fault - 1000, 7) << "SENSORS reports the fault a few ticks after 1.0 s";
}

// 25 motors on 8 buses (6- and 8-byte replies), passive rolling knees, IMU over LCM: the humanoid
// stands under a PD hold through the hardware stack for 3 s.
TEST(HwBridgeProcess, HumanoidStandsOnEightBusesWithCoupledKnees) {
  HwStack s("humanoid", 44);
  ASSERT_GT(s.status.count("hw_bridge"), 0u) << "hw_bridge did not start";
  s.start_pd_hold({"--kp", "2000", "--kd", "10", "--exit-after-ticks", "3000"});
  const int pd = s.spin_until_exit(s.pd_hold, 120.0);
  s.spin_until([&] { return s.ground_truth.count(3000) > 0 && s.sensors.count(3000) > 0; }, 5.0);
  ASSERT_TRUE(exited_ok(pd)) << "pd_hold missed ticks or did not finish";
  s.pd_hold = -1;
  ASSERT_TRUE(exited_ok(s.stop_bridge()));
  const auto report = s.stop_emulator();
  ASSERT_FALSE(report.empty());
  if (s.sensors_mono_us.count(100) && s.sensors_mono_us.count(3000)) {
    std::printf(
        "  lockstep real-time factor (humanoid, 25 motors, 8 buses): %.2f\n",
        2.9 / (1e-6 * static_cast<double>(s.sensors_mono_us.at(3000) - s.sensors_mono_us.at(100))));
  }
  EXPECT_EQ(report.at("motors"), 25);
  EXPECT_EQ(report.at("exit_motor_mode_motors"), 25);
  EXPECT_GE(report.at("damping_rounds_before_exit"), 250) << "0.3 s of damping on SIGTERM before exit-motor-mode";
  // The run is ticks 1..3000; what follows is the bridge's shutdown damping (the robot sinks).
  ASSERT_FALSE(s.ground_truth.empty());
  auto gt_it = s.ground_truth.upper_bound(3000);
  ASSERT_NE(gt_it, s.ground_truth.begin());
  const auto& gt_end = (--gt_it)->second;  // (this test's subscriber may drop one)
  ASSERT_GE(gt_end.seq, 2900);
  const double z0 = s.ground_truth.begin()->second.base_pos[2], z1 = gt_end.base_pos[2];
  std::printf("  base height %.4f -> %.4f m after 3 s; other contacts %d\n", z0, z1,
              gt_end.num_other_contacts);
  EXPECT_GT(z1, z0 - 0.05) << "the humanoid sank or fell";
  EXPECT_EQ(gt_end.num_other_contacts, 0) << "a fall: non-foot ground contact";
  auto last_it = s.sensors.upper_bound(3000);
  ASSERT_NE(last_it, s.sensors.begin());
  const auto& last = (--last_it)->second;
  ASSERT_EQ(last.num_joints, 27);
  EXPECT_EQ(last.num_feet, 2);
  EXPECT_EQ(last.q[3], last.q[4]) << "l_knee_proximal reads its distal driver";
  EXPECT_EQ(last.q[10], last.q[11]) << "r_knee_proximal reads its distal driver";
  EXPECT_GT(last.imu_quat[0], 0.99) << "IMU from the emulator over LCM";
  ASSERT_EQ(last.foot_wrench.size(), 2u);
  const double fz = last.foot_wrench[0][2] + last.foot_wrench[1][2];
  const double weight =
      9.81 * rpc::model::Model::from_urdf(kRoot + "/config/robots/humanoid/humanoid.urdf",
                                          rpc::model::BaseType::kFloating)
                 .total_mass();
  std::printf("  SENSORS foot fz %.1f + %.1f N, robot weight %.1f N\n", last.foot_wrench[0][2],
              last.foot_wrench[1][2], weight);
  EXPECT_NEAR(fz, weight, 0.1 * weight)
      << "foot force source (emulated F/T sensors) reaches SENSORS";
  for (const auto& [seq, m] : s.sensors) {
    if (seq > 5 && seq <= 3000) {
      ASSERT_EQ(m.bridge_mode, +rpc::sensors_t::MODE_NORMAL) << "seq " << seq;
    }
  }
}

// The test is the controller: valid PD commands, one NaN command, then an e-stop and its release.
TEST(HwBridgeProcess, NanCommandRejectedAndEstopHonoured) {
  HwStack s("arm", 43);
  ASSERT_GT(s.status.count("hw_bridge"), 0u);
  rpc::joint_command_t cmd{};
  bool init = false;
  std::map<int64_t, int> mode_at;
  s.node.subscribe<rpc::sensors_t>(
      "SENSORS", [&](const rpc::sensors_t& m, const rpc::test::RxInfo&) {
        if (mode_at.count(m.seq)) return;  // republished tick
        mode_at[m.seq] = m.bridge_mode;
        if (!init) {
          cmd.num_joints = m.num_joints;
          cmd.q_des = m.q;
          cmd.qd_des.assign(m.q.size(), 0.0);
          cmd.kp.assign(m.q.size(), 300.0);
          cmd.kd.assign(m.q.size(), 5.0);
          cmd.tau_ff.assign(m.q.size(), 0.0);
          init = true;
        }
        if (m.seq == 800) cmd.q_des = m.q;  // after the e-stop: hold where the arm sagged to
        if (m.seq == 600 || m.seq == 800) {
          rpc::estop_t e{};
          e.utime = m.utime;
          e.seq = m.seq;
          e.engaged = m.seq == 600;
          e.source = "test";
          s.node.publish("ESTOP", e);
        }
        rpc::joint_command_t c = cmd;
        c.seq = m.seq;
        c.utime = m.utime;
        if (m.seq == 300) c.kp[3] = std::numeric_limits<double>::quiet_NaN();
        s.node.publish("JOINT_COMMAND", c);
      });
  ASSERT_TRUE(s.spin_until([&] { return mode_at.size() >= 1300; }, 60.0));
  ASSERT_TRUE(s.spin_until(
      [&] {
        return s.status.count("hw_bridge") && s.status.at("hw_bridge").messages_rejected >= 1 &&
               s.status.at("hw_bridge").seq > 1300;
      },
      5.0));
  EXPECT_EQ(s.status.at("hw_bridge").messages_rejected, 1);
  bool nan_named = false, estop_named = false;
  for (const auto& e : s.bridge_errors) {
    std::printf("  hw_bridge last_error: %s\n", e.c_str());
    estop_named = estop_named || e.find("e-stop") != std::string::npos;
  }
  // The rejection is named in the status's breakdown (channel, reason), which keeps it: the
  // last_error text may already be the e-stop's when a status goes out.
  const auto& st = s.status.at("hw_bridge");
  for (int i = 0; i < st.num_rejections; ++i) {
    nan_named = nan_named || (st.rejection_channel[static_cast<std::size_t>(i)] == "JOINT_COMMAND" &&
                              st.rejection_reason[static_cast<std::size_t>(i)] == "invalid");
  }
  EXPECT_TRUE(nan_named);
  EXPECT_TRUE(estop_named);
  ASSERT_TRUE(exited_ok(s.stop_bridge()));
  s.stop_emulator();
  EXPECT_EQ(mode_at[299], +rpc::sensors_t::MODE_NORMAL);
  for (int64_t k = 300; k < 600; ++k)
    ASSERT_EQ(mode_at[k], +rpc::sensors_t::MODE_NORMAL)
        << "NaN set rejected, the previous command stays: seq " << k;
  EXPECT_EQ(mode_at[603], +rpc::sensors_t::MODE_ESTOP) << "e-stop engaged at 600";
  for (int64_t k = 603; k < 800; ++k)
    ASSERT_EQ(mode_at[k], +rpc::sensors_t::MODE_ESTOP) << "latched: seq " << k;
  EXPECT_EQ(mode_at[1300], +rpc::sensors_t::MODE_NORMAL) << "released at 800: gains ramp back in";
}

// Lockstep on the bus and in the bridge: two runs of the same scenario give the same SENSORS.
TEST(HwBridgeProcess, LockstepRunsAreReproducible) {
  std::vector<std::map<int64_t, rpc::sensors_t>> runs;
  std::vector<long long> fingerprints;
  for (int salt : {45, 46}) {
    HwStack s("arm", salt, {"--fingerprint-round", "1000"});
    ASSERT_GT(s.status.count("hw_bridge"), 0u);
    s.start_pd_hold({"--kp", "300", "--kd", "5", "--exit-after-ticks", "1000"});
    ASSERT_TRUE(exited_ok(s.spin_until_exit(s.pd_hold, 60.0)));
    s.pd_hold = -1;
    s.spin_until([&] { return s.sensors.count(1000) > 0; }, 3.0);
    ASSERT_TRUE(exited_ok(s.stop_bridge()));
    const auto report = s.stop_emulator();
    ASSERT_TRUE(report.count("fingerprint"));
    fingerprints.push_back(report.at("fingerprint"));
    runs.push_back(s.sensors);
  }
  // Authoritative: the emulator's true joint state after physics tick 1000, bit for bit.
  EXPECT_NE(fingerprints[0], -1);
  EXPECT_EQ(fingerprints[0], fingerprints[1]) << "lockstep full-stack runs must be bit-identical";
  // And every SENSORS tick both runs' recordings hold (this test's own subscriber may drop
  // datagrams on a loaded host; the processes did not: pd_hold saw no gap).
  int compared = 0, differing = 0;
  for (int64_t k = 1; k <= 1000; ++k) {
    if (!runs[0].count(k) || !runs[1].count(k)) continue;
    differing +=
        runs[0].at(k).q != runs[1].at(k).q || runs[0].at(k).tau != runs[1].at(k).tau ? 1 : 0;
    ++compared;
  }
  EXPECT_GE(compared, 500);
  EXPECT_EQ(differing, 0) << "lockstep full-stack runs must be bit-identical";
}

// A crash of the bridge (SIGSEGV) still sends exit-motor-mode to every motor, and the bridge dies
// by the signal (ExitMotorModeOnSignal in the process shell).
TEST(HwBridgeProcess, CrashOfTheBridgeExitsMotorMode) {
  HwStack s("arm", 47);
  ASSERT_GT(s.status.count("hw_bridge"), 0u);
  s.start_pd_hold({"--kp", "300", "--kd", "5"});
  ASSERT_TRUE(s.spin_until([&] { return s.sensors.count(500) > 0; }, 30.0));
  ::kill(s.bridge, SIGSEGV);
  const int st = s.spin_until_exit(s.bridge, 10.0);
  s.bridge = -1;
  ASSERT_NE(st, -1);
  EXPECT_TRUE(WIFSIGNALED(st) && WTERMSIG(st) == SIGSEGV) << "raw status " << st;
  s.spin_until([] { return false; }, 0.3);
  const auto report = s.stop_emulator();
  ASSERT_FALSE(report.empty());
  std::printf("  after SIGSEGV: exit-motor-mode on %lld/%lld motors\n",
              report.at("exit_motor_mode_motors"), report.at("motors"));
  EXPECT_EQ(report.at("exit_motor_mode_motors"), 8);
}

// Real time (absolute deadlines): robot time is the monotonic clock since the start and tick k
// runs at its deadline (k - 1) servo_dt or later, never ahead of it; late ticks are counted as
// deadline misses, not hidden. (How close to 1000 ticks/s it gets is a property of the host:
// bench_process rate, docs/performance.md.)
TEST(HwBridgeProcess, RealTimeModeNeverRunsAheadOfTheClock) {
  HwStack s("arm", 48, {}, {"--mode", "realtime"});
  ASSERT_GT(s.status.count("hw_bridge"), 0u);
  s.start_pd_hold({"--kp", "300", "--kd", "5"});
  ASSERT_TRUE(s.spin_until([&] { return s.sensors.size() > 1500; }, 60.0));
  const int64_t period_us = 1000;
  int64_t prev_seq = 0, prev_utime = -1, ahead = 0, out_of_order = 0;
  for (const auto& [seq, m] : s.sensors) {
    ahead += m.utime < (seq - 1) * period_us;
    out_of_order += seq <= prev_seq || m.utime <= prev_utime;
    prev_seq = seq;
    prev_utime = m.utime;
  }
  const auto& last = s.sensors.rbegin()->second;
  const auto& st = s.status.at("hw_bridge");
  std::printf("  real time: %zu SENSORS heard up to seq %lld at t = %.3f s; deadline misses %lld; bridge tick "
              "p50 %.0f / p99 %.0f us; mode %d\n",
              s.sensors.size(), static_cast<long long>(last.seq), static_cast<double>(last.utime) * 1e-6,
              static_cast<long long>(st.deadline_misses), st.compute_p50_us, st.compute_p99_us, last.bridge_mode);
  EXPECT_EQ(ahead, 0) << "a tick ran before its deadline";
  EXPECT_EQ(out_of_order, 0) << "seq and utime increase together";
  // (No assertion on the mode: on a loaded host without real-time priorities, replies can come
  // later than the bridge's reply deadline, and the silent-motor fault is then the right answer.)
  ASSERT_TRUE(exited_ok(s.stop_bridge()));
}

// Without motors answering enter-motor-mode, the bridge refuses to run: exit 1 after
// startup_timeout (5 s), naming the motors (on stderr), and publishes no SENSORS.
TEST(HwBridgeProcess, BridgeRefusesToStartWithoutMotors) {
  const std::string url = rpc::test::unique_udpm_url(49);
  rpc::test::LcmNode node(url);
  int sensors = 0;
  node.subscribe<rpc::sensors_t>(
      "SENSORS", [&](const rpc::sensors_t&, const rpc::test::RxInfo&) { ++sensors; });
  const pid_t bridge = rpc::test::spawn(
      {rpc::test::bin("hw_bridge"), "--config", kRoot + "/config/hw/arm.yaml", "--lcm", url,
       "--udp-port-base", std::to_string(rpc::test::unique_udp_port_base(49))});
  ASSERT_GT(bridge, 0);
  int st = -1;
  const int64_t end = rpc::runtime::mono_us() + 20000000;
  while (rpc::runtime::mono_us() < end && ::waitpid(bridge, &st, WNOHANG) != bridge)
    node.handle_timeout(20);
  if (!WIFEXITED(st)) rpc::test::kill_and_reap(bridge);
  EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 1) << "raw status " << st;
  EXPECT_EQ(sensors, 0);
}

// The shipped launch file starts in order through the supervisor (readiness = first
// PROCESS_STATUS of each) and stops cleanly. It uses the config's default UDP ports (47100..).
TEST(HwBridgeProcess, ArmLaunchFileRunsUnderTheSupervisor) {
  use_test_key();
  const pid_t sup = rpc::test::spawn({rpc::test::bin("rpc_supervisor"), "up", "arm_hw_emulated",
                                      "--launch-dir", kRoot + "/config/launch", "--lcm",
                                      rpc::test::unique_udpm_url(50), "--duration", "3"});
  ASSERT_GT(sup, 0);
  const int st = rpc::test::wait_for(sup, 60.0);
  if (st == -1) rpc::test::kill_and_reap(sup);
  EXPECT_TRUE(exited_ok(st)) << "raw status " << st;
}

// "The humanoid balances through hw_bridge + emulator": the unchanged estimator and controller
// configs of the sim launch, the bridge swapped for motor_emulator + hw_bridge (lockstep), 10 s of
// robot time with a 50 N push and sway; rpc_scenario exits 0 only without a fall.
TEST(HwBridgeProcess, HumanoidBalancesThroughTheHardwareStack) {
  use_test_key();
  for (const char* b : {"estimator", "controller", "rpc_scenario", "rpc_supervisor"}) {
    if (::access(rpc::test::bin(b).c_str(), X_OK) != 0) GTEST_SKIP() << b << " not built";
  }
  const pid_t sup = rpc::test::spawn(
      {rpc::test::bin("rpc_supervisor"), "up", "humanoid_hw_ihwbc_kf", "--launch-dir",
       kRoot + "/tests/hw_bridge/launch", "--lcm", rpc::test::unique_udpm_url(51)});
  ASSERT_GT(sup, 0);
  const int st = rpc::test::wait_for(sup, 240.0);
  if (st == -1) rpc::test::kill_and_reap(sup);
  EXPECT_TRUE(exited_ok(st)) << "the scenario saw a fall or no progress (raw status " << st << ")";
}

// Authenticated commands (--auth-key): the test is a hostile controller, then the real one.
// Unsigned commands never reach a motor (the bridge stays in damping, the motors never see the
// hostile kp), signed ones do; a replayed signed datagram is refused; an unsigned e-stop is
// obeyed but its unsigned release is not; a signed release is.
TEST(HwBridgeProcess, OnlyAuthenticatedCommandsReachTheMotors) {
  const std::string key = testing::TempDir() + "/hw_auth_" + std::to_string(::getpid()) + ".key";
  {
    std::ofstream(key, std::ios::binary) << std::string(32, 'z');
    ::chmod(key.c_str(), 0600);
  }
  // Real time: a rejected (unauthenticated) command does not advance a lockstep bridge. Without
  // real-time priorities (RPC_NO_REALTIME, a loaded CI host) the emulator's replies can miss the
  // 0.5 ms reply window for several ticks in a row, and the silent-motor fault is then the right
  // answer (RealTimeModeNeverRunsAheadOfTheClock); this test is about authentication, so its
  // bridge config tolerates late replies (max_missed_replies 1000 instead of 3).
  const std::string cfg = testing::TempDir() + "/hw_auth_arm_" + std::to_string(::getpid()) + ".yaml";
  {
    std::ifstream in(kRoot + "/config/hw/arm.yaml");
    std::stringstream text;
    text << in.rdbuf();
    std::string yaml = text.str();
    const std::string from = "max_missed_replies: 3";
    const auto at = yaml.find(from);
    ASSERT_NE(at, std::string::npos) << "config/hw/arm.yaml changed: update this test";
    yaml.replace(at, from.size(), "max_missed_replies: 1000");
    std::ofstream(cfg) << yaml;
  }
  HwStack s("arm", 49, {}, {"--config", cfg, "--auth-key", key, "--mode", "realtime"});
  ASSERT_GT(s.status.count("hw_bridge"), 0u);
  rpc::auth::Signer signer(rpc::auth::load_key(key));
  const double kHostileKp = 77.0, kRealKp = 300.0;
  std::map<int64_t, int> mode_at;
  std::vector<uint8_t> replay;
  rpc::joint_command_t cmd{};
  auto send = [&](const rpc::sensors_t& m, double kp, bool sign) {
    rpc::joint_command_t c = cmd;
    c.seq = m.seq;
    c.utime = m.utime;
    c.kp.assign(m.q.size(), kp);
    rpc::auth::publish(s.node.bus(), "JOINT_COMMAND", c, sign ? &signer : nullptr);
    if (sign && m.seq == 300) replay.assign(s.node.bus().encode_buffer().begin(),
                                            s.node.bus().encode_buffer().begin() + c.getEncodedSize());
  };
  s.node.subscribe<rpc::sensors_t>("SENSORS", [&](const rpc::sensors_t& m, const rpc::test::RxInfo&) {
    if (mode_at.count(m.seq)) return;
    mode_at[m.seq] = m.bridge_mode;
    if (cmd.num_joints == 0) {
      cmd.num_joints = m.num_joints;
      cmd.q_des = m.q;
      cmd.qd_des.assign(m.q.size(), 0.0);
      cmd.kd.assign(m.q.size(), 5.0);
      cmd.tau_ff.assign(m.q.size(), 0.0);
    }
    rpc::estop_t e{};
    e.utime = m.utime;
    e.seq = m.seq;
    e.source = "test";
    if (m.seq == 500) {  // an unsigned e-stop: obeyed
      e.engaged = true;
      rpc::auth::publish(s.node.bus(), "ESTOP", e, nullptr);
    } else if (m.seq == 600) {  // its unsigned release: refused
      rpc::auth::publish(s.node.bus(), "ESTOP", e, nullptr);
    } else if (m.seq == 700) {  // a signed release
      rpc::auth::publish(s.node.bus(), "ESTOP", e, &signer);
    }
    if (m.seq == 400 && !replay.empty()) s.node.bus().publish_raw("JOINT_COMMAND", replay.data(), static_cast<int>(replay.size()));
    send(m, m.seq < 100 ? kHostileKp : kRealKp, m.seq >= 100);  // ticks 1..99 unsigned (hostile: the arm damps)
  });
  ASSERT_TRUE(s.spin_until([&] { return mode_at.size() >= 1000; }, 120.0));
  ASSERT_TRUE(s.spin_until([&] { return s.status.at("hw_bridge").seq > 1000; }, 5.0));
  ASSERT_TRUE(exited_ok(s.stop_bridge()));
  s.stop_emulator();
  int normal_before = 0, seen_before = 0;
  for (const auto& [k, mode] : mode_at) {
    if (k < 2 || k >= 100) continue;
    ++seen_before;
    normal_before += mode == +rpc::sensors_t::MODE_NORMAL;
  }
  auto mode_from = [&](int64_t k) {  // (this test's subscriber may miss a tick in real time)
    const auto it = mode_at.lower_bound(k);
    return it == mode_at.end() ? -1 : it->second;
  };
  const auto& st = s.status.at("hw_bridge");
  long long unauth = 0;
  for (int i = 0; i < st.num_rejections; ++i) {
    if (st.rejection_channel[static_cast<std::size_t>(i)] == "JOINT_COMMAND") unauth += st.rejection_count[static_cast<std::size_t>(i)];
  }
  std::printf("  unsigned (kp %.0f): %d of %d ticks in normal mode (the others damping), JOINT_COMMAND rejected %lld\n",
              kHostileKp, normal_before, seen_before, unauth);
  EXPECT_EQ(normal_before, 0) << "no unsigned command was applied";
  EXPECT_GE(unauth, seen_before + 1) << "every unsigned command and the replay were rejected and counted";
  EXPECT_EQ(mode_from(350), +rpc::sensors_t::MODE_NORMAL) << "signed commands are applied";
  EXPECT_EQ(mode_from(550), +rpc::sensors_t::MODE_ESTOP) << "an unsigned e-stop is obeyed";
  EXPECT_EQ(mode_from(650), +rpc::sensors_t::MODE_ESTOP) << "its unsigned release is not";
  EXPECT_EQ(mode_from(950), +rpc::sensors_t::MODE_NORMAL) << "a signed release is";
  std::remove(key.c_str());
  std::remove(cfg.c_str());
}
