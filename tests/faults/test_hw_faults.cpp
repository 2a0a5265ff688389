// Fault campaign through the emulated hardware (issue 14): motor_emulator (MuJoCo behind 25 MIT
// motors on 8 UDP CAN buses) + hw_bridge, lockstep, commands authenticated, KF estimator and
// IHWBC controller, the humanoid balancing.
//   - kill -9 of the controller: the supervisor restarts it (launch `restart: on-failure`); the
//     bridge holds meanwhile; 5 s of robot time later the humanoid stands as before (2 cm).
//   - kill -9 of the supervisor: the motors (an emulator started by the test, outliving the
//     supervisor as real motors do) see every child gone within 1 s, and the bridge damping for
//     its shutdown_damping_time before exit-motor-mode, on every motor.
// Figures printed; the assertions are behaviour.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>

#include "fault_run.hpp"

namespace {

using rpc::test::RobotWatch;
using rpc::test::Supervised;

const std::string kRoot = RPC_SOURCE_DIR;
const std::string kLaunchDir = kRoot + "/tests/faults/launch";

// A key for the launch's authenticated commands (the *_hw* launches require one).
struct AuthKey {
  std::string path = testing::TempDir() + "/hw_faults_" + std::to_string(::getpid()) + ".key";
  AuthKey() {
    std::ofstream(path, std::ios::binary) << std::string(32, 'k');
    ::chmod(path.c_str(), 0600);
    ::setenv("RPC_AUTH_KEY", path.c_str(), 1);
  }
  ~AuthKey() { std::remove(path.c_str()); }
};

std::map<std::string, long long> read_report(const std::string& path) {
  std::map<std::string, long long> r;
  std::ifstream f(path);
  std::string key;
  long long v = 0;
  while (f >> key >> v) r[key.substr(0, key.size() - 1)] = v;
  return r;
}

// Running (a zombie has exited: its reaper, init here, is not ours).
bool alive(pid_t pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/stat");
  std::string stat;
  if (!std::getline(f, stat)) return false;
  const auto paren = stat.rfind(')');
  return paren != std::string::npos && paren + 2 < stat.size() && stat[paren + 2] != 'Z';
}

std::vector<pid_t> children_of(const Supervised& s) {
  std::vector<pid_t> pids;
  const std::string out = s.output();
  const std::regex re("started [^ ]+ +pid ([0-9]+)");
  for (auto it = std::sregex_iterator(out.begin(), out.end(), re); it != std::sregex_iterator(); ++it)
    pids.push_back(std::stoi((*it)[1]));
  return pids;
}

TEST(HwFaults, ControllerKilledIsRestartedAndTheHumanoidStands) {
  AuthKey key;
  const std::string url = rpc::test::unique_udpm_url(811);
  RobotWatch robot(url);
  Supervised sup = rpc::test::start_launch(kLaunchDir, "humanoid_hw_restart", url);
  ASSERT_TRUE(robot.spin_until([&] { return robot.state == "Balance" && robot.utime > 3000000; }, 120.0))
      << "never balanced\n" << sup.output();
  const double z_before = robot.mean_base_z(0.5);
  const pid_t victim = sup.pid_of("controller");
  ASSERT_GT(victim, 0) << sup.output();
  robot.reset_counts();
  const int64_t t_kill = robot.utime;
  ASSERT_EQ(::kill(victim, SIGKILL), 0);
  ASSERT_TRUE(robot.spin_until([&] { return sup.output().find("restarted controller") != std::string::npos; }, 30.0))
      << sup.output();
  ASSERT_TRUE(robot.spin_until([&] { return robot.utime > t_kill + 5000000; }, 60.0)) << sup.output();
  const double z_after = robot.mean_base_z(0.5);
  std::printf("[faults] hw controller kill -9: bridge ticks hold %lld, damping %lld, normal %lld; base %.4f -> %.4f m "
              "(min %.4f); state %s\n",
              static_cast<long long>(robot.mode_ticks[+rpc::sensors_t::MODE_HOLD]),
              static_cast<long long>(robot.mode_ticks[+rpc::sensors_t::MODE_DAMPING]),
              static_cast<long long>(robot.mode_ticks[+rpc::sensors_t::MODE_NORMAL]), z_before, z_after,
              robot.min_base_z, robot.state.c_str());
  EXPECT_EQ(robot.mode, +rpc::sensors_t::MODE_NORMAL) << "the bridge follows the new controller";
  EXPECT_EQ(robot.mode_ticks[+rpc::sensors_t::MODE_DAMPING], 0);
  EXPECT_EQ(robot.state, "Balance");
  EXPECT_NEAR(z_after, z_before, 0.02) << "standing as before";
  EXPECT_EQ(robot.other_contacts, 0) << "nothing but the feet touched the ground";
  ::kill(sup.pid, SIGINT);
  EXPECT_NE(rpc::test::wait_for(sup.pid, 30.0), -1);
}

TEST(HwFaults, SupervisorKilledLeavesNoChildAndTheBridgeDampsBeforeExit) {
  AuthKey key;
  const std::string url = rpc::test::unique_udpm_url(812);
  const std::string report = testing::TempDir() + "/hw_faults_emu_" + std::to_string(::getpid()) + ".yaml";
  std::remove(report.c_str());
  struct Reaper {
    pid_t pid;
    ~Reaper() { rpc::test::kill_and_reap(pid); }
  };
  const pid_t emulator = rpc::test::spawn({rpc::test::bin("motor_emulator"), "--config",
                                           kRoot + "/config/hw/humanoid_emulator.yaml", "--lcm", url, "--name",
                                           "motor_emulator", "--udp-port-base", "47900", "--report", report});
  const Reaper emulator_guard{emulator};
  RobotWatch robot(url);
  Supervised sup = rpc::test::start_launch(kLaunchDir, "humanoid_hw_control", url);
  const Reaper sup_guard{sup.pid};
  ASSERT_TRUE(robot.spin_until([&] { return robot.state == "Balance" && robot.utime > 3000000; }, 120.0))
      << "never balanced\n" << sup.output();
  const std::vector<pid_t> children = children_of(sup);
  ASSERT_EQ(children.size(), 3u) << sup.output();
  ASSERT_EQ(::kill(sup.pid, SIGKILL), 0);
  rpc::test::wait_for(sup.pid, 5.0);
  const auto t0 = std::chrono::steady_clock::now();
  double gone_after = -1.0;
  while (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(1)) {
    bool any = false;
    for (pid_t c : children) any = any || alive(c);
    if (!any) {
      gone_after = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      break;
    }
    usleep(2000);
  }
  ::kill(emulator, SIGTERM);
  ASSERT_NE(rpc::test::wait_for(emulator, 20.0), -1);
  const auto r = read_report(report);
  std::printf("[faults] hw supervisor kill -9: every child gone after %.0f ms; emulator: %lld damping rounds before "
              "exit-motor-mode, exit-motor-mode on %lld/%lld motors\n",
              1e3 * gone_after, r.count("damping_rounds_before_exit") ? r.at("damping_rounds_before_exit") : -1,
              r.count("exit_motor_mode_motors") ? r.at("exit_motor_mode_motors") : -1,
              r.count("motors") ? r.at("motors") : -1);
  EXPECT_GE(gone_after, 0.0) << "a child outlived the supervisor by 1 s";
  ASSERT_FALSE(r.empty()) << "no emulator report";
  EXPECT_EQ(r.at("exit_motor_mode_motors"), r.at("motors"));
  // 0.3 s of shutdown damping at 1 kHz, wall-paced; rounds the emulator saw (a loaded host may
  // stretch a round, never drop the damping).
  EXPECT_GE(r.at("damping_rounds_before_exit"), 100) << "the bridge damped before exit-motor-mode";
  std::remove(report.c_str());
}

}  // namespace
