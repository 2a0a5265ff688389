// Fault campaign, processes (issue 14): the humanoid balancing in MuJoCo in real time under the
// real supervisor (tests/faults/launch/humanoid_rt_restart.yaml: estimator and controller with
// `restart: on-failure` and `liveness: {timeout: 0.15, on_hang: restart}`), then one servo-path
// process is killed (-9) or hung (SIGSTOP):
//   - the supervisor names it (a hang within the liveness timeout) and restarts it;
//   - meanwhile the bridge holds the last command (robot.yaml hold_time 0.5 s), then the new
//     process takes over (Initialize -> StandUp -> Balance from the current posture);
//   - 5 s later the humanoid stands: base height within 2 cm of before, nothing but the feet on
//     the ground.
// The figures (detection time, hold ticks, damping ticks, height change) are printed; the
// assertions are the behaviour (restarted, standing), not wall-clock speeds.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fault_run.hpp"

namespace {

using rpc::test::RobotWatch;
using rpc::test::Supervised;

const std::string kLaunchDir = std::string(RPC_SOURCE_DIR) + "/tests/faults/launch";

struct Fault {
  const char* process;
  int signal;
};

std::string fault_name(const ::testing::TestParamInfo<Fault>& i) {
  return std::string(i.param.process) + (i.param.signal == SIGKILL ? "_Kill9" : "_Sigstop");
}

class RestartWhileBalancing : public ::testing::TestWithParam<Fault> {};

TEST_P(RestartWhileBalancing, RestartedAndStillStanding) {
  const Fault f = GetParam();
  const std::string url = rpc::test::unique_udpm_url(700 + f.signal + (f.process[0] == 'c' ? 50 : 0));
  RobotWatch robot(url);
  Supervised sup = rpc::test::start_launch(kLaunchDir, "humanoid_rt_restart", url);
  ASSERT_TRUE(robot.spin_until([&] { return robot.state == "Balance" && robot.utime > 3000000; }, 60.0))
      << "never balanced\n" << sup.output();
  const double z_before = robot.mean_base_z(0.5);
  const pid_t victim = sup.pid_of(f.process);
  ASSERT_GT(victim, 0) << sup.output();
  robot.reset_counts();
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(::kill(victim, f.signal), 0);
  const std::string restarted = std::string("restarted ") + f.process;
  ASSERT_TRUE(robot.spin_until([&] { return sup.output().find(restarted) != std::string::npos; }, 30.0))
      << sup.output();
  const double t_restart = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  robot.spin_for(5.0);
  const double z_after = robot.mean_base_z(0.5);
  const std::string out = sup.output();
  std::printf("[faults] %s %s: restart line after %.0f ms; bridge ticks hold %lld, damping %lld, normal %lld; "
              "base %.4f -> %.4f m (min %.4f); state %s\n",
              f.process, f.signal == SIGKILL ? "kill -9" : "SIGSTOP", 1e3 * t_restart,
              static_cast<long long>(robot.mode_ticks[+rpc::sensors_t::MODE_HOLD]),
              static_cast<long long>(robot.mode_ticks[+rpc::sensors_t::MODE_DAMPING]),
              static_cast<long long>(robot.mode_ticks[+rpc::sensors_t::MODE_NORMAL]), z_before, z_after,
              robot.min_base_z, robot.state.c_str());
  if (f.signal == SIGSTOP) {
    EXPECT_NE(out.find(std::string("'") + f.process + "' (pid " + std::to_string(victim) + ") is hung"),
              std::string::npos)
        << out;
  }
  EXPECT_EQ(robot.mode, +rpc::sensors_t::MODE_NORMAL) << "the bridge follows the new process";
  EXPECT_EQ(robot.state, "Balance");
  EXPECT_NEAR(z_after, z_before, 0.02) << "standing as before";
  EXPECT_EQ(robot.other_contacts, 0) << "nothing but the feet touched the ground";
  ::kill(sup.pid, SIGINT);
  EXPECT_NE(rpc::test::wait_for(sup.pid, 20.0), -1);
}

// A hung bridge (SIGSTOP): named by the supervisor within the liveness timeout (launch: sim_bridge
// `liveness: {timeout: 0.15, on_hang: report}`: the robot is the bridge, nothing to restart);
// the world stops with it. On SIGCONT 0.5 s later the servo loop resumes: the bridge skips the
// missed deadlines (counted), estimator and controller follow, the humanoid still balances.
TEST(HungBridge, NamedAndTheLoopResumesOnSigcont) {
  const std::string url = rpc::test::unique_udpm_url(790);
  RobotWatch robot(url);
  Supervised sup = rpc::test::start_launch(kLaunchDir, "humanoid_rt_restart", url);
  ASSERT_TRUE(robot.spin_until([&] { return robot.state == "Balance" && robot.utime > 3000000; }, 60.0))
      << "never balanced\n" << sup.output();
  const double z_before = robot.mean_base_z(0.5);
  const pid_t bridge = sup.pid_of("sim_bridge");
  ASSERT_GT(bridge, 0);
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(::kill(bridge, SIGSTOP), 0);
  const std::string named = "'sim_bridge' (pid " + std::to_string(bridge) + ") is hung";
  ASSERT_TRUE(robot.spin_until([&] { return sup.output().find(named) != std::string::npos; }, 10.0)) << sup.output();
  const double t_named = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  robot.spin_for(std::max(0.0, 0.5 - t_named));
  robot.reset_counts();
  ASSERT_EQ(::kill(bridge, SIGCONT), 0);
  robot.spin_for(5.0);
  const double z_after = robot.mean_base_z(0.5);
  std::printf("[faults] sim_bridge SIGSTOP: named after %.0f ms; SIGCONT at 0.5 s; then bridge ticks normal %lld hold %lld "
              "damping %lld; base %.4f -> %.4f m (min %.4f); state %s\n",
              1e3 * t_named, static_cast<long long>(robot.mode_ticks[+rpc::sensors_t::MODE_NORMAL]),
              static_cast<long long>(robot.mode_ticks[+rpc::sensors_t::MODE_HOLD]),
              static_cast<long long>(robot.mode_ticks[+rpc::sensors_t::MODE_DAMPING]), z_before, z_after,
              robot.min_base_z, robot.state.c_str());
  EXPECT_EQ(sup.output().find("restarted sim_bridge"), std::string::npos) << "the bridge is reported, not restarted";
  EXPECT_EQ(robot.mode, +rpc::sensors_t::MODE_NORMAL);
  EXPECT_EQ(robot.state, "Balance");
  EXPECT_NEAR(z_after, z_before, 0.02);
  EXPECT_EQ(robot.other_contacts, 0);
  ::kill(sup.pid, SIGINT);
  EXPECT_NE(rpc::test::wait_for(sup.pid, 20.0), -1);
}

// Mid-walk (lockstep: the world waits for the restarted process, so what is tested is the hand-over
// in the middle of a step, not a race): the humanoid walks 2 x 4 steps (DCM planner, KF, IHWBC;
// tests/faults/launch/humanoid_walk_restart.yaml) and one process is killed (-9) in the middle of
// the first walk's second step. The scenario fails the run on a fall. Expected: the planner is
// restarted and the walk goes on (the controller holds its plan; the second walk is answered
// by the new planner); a restarted controller or estimator takes over from the bridge's hold in
// Initialize -> StandUp -> Balance (the walk in progress is abandoned, the swing foot set down
// by StandUp), and the second walk-forward walks.
class RestartWhileWalking : public ::testing::TestWithParam<const char*> {};

TEST_P(RestartWhileWalking, RestartedAndTheWalkFinishesOrStopsWithoutAFall) {
  const std::string victim_name = GetParam();
  const std::string url = rpc::test::unique_udpm_url(760 + static_cast<int>(victim_name[0]) % 37);
  RobotWatch robot(url);
  ::setenv("RPC_NO_REALTIME", "1", 1);
  Supervised sup = rpc::test::start_launch(kLaunchDir, "humanoid_walk_restart", url);
  // Plan start 2.05 s, 0.7 s steps after a first transfer: 3.3 s is the middle of the second step.
  ASSERT_TRUE(robot.spin_until([&] { return robot.utime > 3300000; }, 120.0)) << "never walked\n" << sup.output();
  const pid_t victim = sup.pid_of(victim_name);
  ASSERT_GT(victim, 0) << sup.output();
  robot.reset_counts();
  const double x_kill = robot.base_x;
  ASSERT_EQ(::kill(victim, SIGKILL), 0);
  int st = -1;
  robot.spin_until([&] { return ::waitpid(sup.pid, &st, WNOHANG) == sup.pid; }, 180.0);
  const std::string out = sup.output();
  std::printf("[faults] %s kill -9 mid-walk at base x %.3f m: bridge ticks hold %lld, damping %lld; min base z %.4f m; "
              "final base x %.3f m; %s\n",
              victim_name.c_str(), x_kill, static_cast<long long>(robot.mode_ticks[+rpc::sensors_t::MODE_HOLD]),
              static_cast<long long>(robot.mode_ticks[+rpc::sensors_t::MODE_DAMPING]), robot.min_base_z, robot.base_x,
              out.find("without a fall") != std::string::npos ? "no fall" : "FELL");
  EXPECT_NE(out.find("restarted " + victim_name), std::string::npos) << out;
  EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << "the scenario saw a fall or a process failed\n" << out;
  EXPECT_EQ(robot.mode_ticks[+rpc::sensors_t::MODE_DAMPING], 0);
  EXPECT_GT(robot.base_x, x_kill + 0.2) << "the second walk (after the restart) walked";
}

INSTANTIATE_TEST_SUITE_P(Faults, RestartWhileWalking, ::testing::Values("controller", "estimator", "planner"),
                         [](const ::testing::TestParamInfo<const char*>& i) { return std::string(i.param); });

INSTANTIATE_TEST_SUITE_P(Faults, RestartWhileBalancing,
                         ::testing::Values(Fault{"controller", SIGKILL}, Fault{"controller", SIGSTOP},
                                           Fault{"estimator", SIGKILL}, Fault{"estimator", SIGSTOP}),
                         fault_name);

}  // namespace
