// sim_bridge as a real process over real udpm LCM: a 1000-tick lockstep run
// against a controller process loses no tick (the controller sees every seq,
// the bridge never steps without the tick's command); two runs give identical SENSORS
// streams; a NaN command and a stale command put the robot in damping and are
// counted in PROCESS_STATUS.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <limits>
#include <map>

#include "../runtime/test_helpers.hpp"
#include "rpc/joint_command_t.hpp"
#include "rpc/process_status_t.hpp"
#include "rpc/runtime/lcm_node.hpp"
#include "rpc/sensors_t.hpp"

namespace {

const std::string kRoot = RPC_SOURCE_DIR;

int run_supervised(const std::string& log, int salt) {
  const pid_t pid = rpc::test::spawn({rpc::test::bin("rpc_supervisor"), "up", "lockstep_pd_hold", "--launch-dir",
                                      kRoot + "/tests/sim_bridge/launch", "--lcm", rpc::test::unique_udpm_url(salt),
                                      "--log", log});
  const int status = rpc::test::wait_for(pid, 120.0);
  if (status == -1) rpc::test::kill_and_reap(pid);
  return status;
}

// seq -> encoded payload of the first SENSORS with that seq. Also returns the
// largest tick count and lockstep-timeout count sim_bridge reported.
std::map<int64_t, std::vector<uint8_t>> read_sensors(const std::string& log, int64_t* ticks, int64_t* timeouts) {
  std::map<int64_t, std::vector<uint8_t>> out;
  lcm::LogFile file(log, "r");
  EXPECT_TRUE(file.good()) << log;
  *ticks = 0;
  *timeouts = -1;
  while (const lcm::LogEvent* ev = file.readNextEvent()) {
    if (ev->channel == "SENSORS") {
      rpc::sensors_t m;
      EXPECT_EQ(m.decode(ev->data, 0, ev->datalen), ev->datalen);
      const auto* p = static_cast<const uint8_t*>(ev->data);
      out.emplace(m.seq, std::vector<uint8_t>(p, p + ev->datalen));
    } else if (ev->channel == "PROCESS_STATUS") {
      rpc::process_status_t st;
      EXPECT_EQ(st.decode(ev->data, 0, ev->datalen), ev->datalen);
      if (st.name == "sim_bridge" && st.ticks >= *ticks) {
        *ticks = st.ticks;
        *timeouts = st.messages_dropped;  // lockstep ticks stepped without their command
      }
    }
  }
  return out;
}

}  // namespace

TEST(SimBridgeProcess, LockstepLosesNoTickAndIsReproducible) {
  const std::string log_a = testing::TempDir() + "/lockstep_a_" + std::to_string(::getpid()) + ".lcm";
  const std::string log_b = testing::TempDir() + "/lockstep_b_" + std::to_string(::getpid()) + ".lcm";
  const int sa = run_supervised(log_a, 31);
  ASSERT_TRUE(WIFEXITED(sa) && WEXITSTATUS(sa) == 0) << "pd_hold saw a gap or the run failed";
  const int sb = run_supervised(log_b, 32);
  ASSERT_TRUE(WIFEXITED(sb) && WEXITSTATUS(sb) == 0);
  // No tick lost: pd_hold (the scenario) exits 0 only if it saw SENSORS 1..1000 without a gap,
  // and sim_bridge stepped every tick on its own command (no lockstep timeout).
  int64_t ticks_a = 0, ticks_b = 0, timeouts_a = 0, timeouts_b = 0;
  const auto a = read_sensors(log_a, &ticks_a, &timeouts_a);
  const auto b = read_sensors(log_b, &ticks_b, &timeouts_b);
  EXPECT_GE(ticks_a, 1000);
  EXPECT_GE(ticks_b, 1000);
  EXPECT_EQ(timeouts_a, 0) << "a lockstep tick ran without its JOINT_COMMAND";
  EXPECT_EQ(timeouts_b, 0);
  // Same scenario, same bytes, on every tick both logs hold. lcm-logger is an
  // observer that may drop a datagram on a loaded machine; the comparison must
  // still cover nearly the whole run to mean something.
  int compared = 0, differing = 0;
  for (int64_t k = 1; k <= 1000; ++k) {
    if (a.count(k) == 0 || b.count(k) == 0) continue;
    ++compared;
    differing += a.at(k) != b.at(k) ? 1 : 0;
  }
  EXPECT_GE(compared, 990);
  EXPECT_EQ(differing, 0);
  std::remove(log_a.c_str());
  std::remove(log_b.c_str());
}

// A test controller over LCM: valid commands, then one with NaN, then valid,
// then stale ones (utime frozen): the bridge reports damping in SENSORS and
// counts the rejection in PROCESS_STATUS.
TEST(SimBridgeProcess, NanAndStaleCommandsMeanDamping) {
  const std::string url = rpc::test::unique_udpm_url(33);
  const pid_t bridge = rpc::test::spawn({rpc::test::bin("sim_bridge"), "--config", kRoot + "/config/sim/arm_mujoco.yaml",
                                         "--lcm", url, "--name", "sim_bridge"});
  ASSERT_GT(bridge, 0);
  rpc::runtime::LcmNode node(url);
  auto& status = node.subscribe_latest<rpc::process_status_t>("PROCESS_STATUS");
  std::map<int64_t, int> mode_at;
  rpc::joint_command_t cmd;
  bool init = false;
  int64_t frozen_utime = -1;
  node.subscribe<rpc::sensors_t>("SENSORS", [&](const rpc::sensors_t& s, const rpc::runtime::RxInfo&) {
    mode_at[s.seq] = s.bridge_mode;
    if (!init) {
      cmd.num_joints = s.num_joints;
      cmd.q_des = s.q;
      cmd.qd_des.assign(s.q.size(), 0.0);
      cmd.kp.assign(s.q.size(), 100.0);
      cmd.kd.assign(s.q.size(), 5.0);
      cmd.tau_ff.assign(s.q.size(), 0.0);
      init = true;
    }
    rpc::joint_command_t c = cmd;
    c.seq = s.seq;
    c.utime = s.utime;
    if (s.seq == 100) c.tau_ff[2] = std::numeric_limits<double>::quiet_NaN();
    if (s.seq >= 300) {
      if (frozen_utime < 0) frozen_utime = s.utime;
      c.utime = frozen_utime;  // the controller is stuck on an old tick
    }
    node.publish("JOINT_COMMAND", c);
  });
  const int64_t deadline = rpc::runtime::mono_us() + 60000000;
  while (mode_at.size() < 420 && rpc::runtime::mono_us() < deadline) node.handle_timeout(50);
  // Wait for a PROCESS_STATUS published after the NaN command.
  const int64_t status_deadline = rpc::runtime::mono_us() + 3000000;
  while ((!status.has() || status.get().messages_rejected < 1) && rpc::runtime::mono_us() < status_deadline) {
    node.handle_timeout(50);
  }
  ::kill(bridge, SIGTERM);
  const int st = rpc::test::wait_for(bridge, 10.0);
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << "sim_bridge must stop cleanly on SIGTERM";
  ASSERT_GE(mode_at.size(), 420u);
  // SENSORS(k) reports the mode used to step tick k - 1.
  EXPECT_EQ(mode_at[99], +rpc::sensors_t::MODE_NORMAL);
  EXPECT_EQ(mode_at[101], +rpc::sensors_t::MODE_DAMPING) << "NaN command must put the robot in damping";
  EXPECT_EQ(mode_at[103], +rpc::sensors_t::MODE_NORMAL) << "the next valid command resumes";
  EXPECT_EQ(mode_at[330], +rpc::sensors_t::MODE_NORMAL) << "30 ms stale: still within the 50 ms timeout";
  EXPECT_EQ(mode_at[360], +rpc::sensors_t::MODE_DAMPING) << "60 ms stale: command timeout";
  ASSERT_TRUE(status.has());
  EXPECT_EQ(status.get().name, "sim_bridge");
  EXPECT_GE(status.get().messages_rejected, 1);
}
