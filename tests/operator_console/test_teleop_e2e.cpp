// Hand targets from the command line, end to end: the arm (sim_bridge, MuJoCo, lockstep) and its
// controller on ground truth; `rpc_send --wait-ack hand ee world x y z [duration]` publishes
// TELEOP, the controller acknowledges it in CONTROLLER_STATUS (last_teleop_*), and the hand gets
// there; an unknown hand and a bad line are refused (the first by the controller, the second by
// the parser before anything is sent). The console's `:hand ...` line is the same parser and
// message factory (test_command_parser).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>

#include "../runtime/test_helpers.hpp"
#include "lcm_pump.hpp"
#include "rpc/controller_status_t.hpp"

namespace {

using rpc::test::LcmNode;
using rpc::test::RxInfo;

const std::string kRoot = RPC_SOURCE_DIR;

int run_send(const std::string& url, const std::vector<std::string>& words, LcmNode& node, std::string* out) {
  std::vector<std::string> args = {rpc::test::bin("rpc_send"), "--lcm", url, "--wait-ack"};
  args.insert(args.end(), words.begin(), words.end());
  const std::string log = testing::TempDir() + "/teleop_send_" + std::to_string(::getpid()) + ".log";
  std::remove(log.c_str());
  const pid_t pid = rpc::test::spawn_logged(args, log);
  int status = -1;
  rpc::test::pump_until(node, [&] { return ::waitpid(pid, &status, WNOHANG) == pid; }, 30.0);
  *out = rpc::test::read_text(log);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(TeleopEndToEnd, RpcSendHandTargetIsAcknowledgedAndReached) {
  const std::string url = rpc::test::unique_udpm_url(611);
  LcmNode node(url);
  rpc::controller_status_t last{};
  int statuses = 0;
  node.subscribe<rpc::controller_status_t>("CONTROLLER_STATUS", [&](const rpc::controller_status_t& m, const RxInfo&) {
    last = m;
    ++statuses;
  });
  const pid_t bridge = rpc::test::spawn({rpc::test::bin("sim_bridge"), "--config", kRoot + "/config/sim/arm_mujoco.yaml",
                                         "--lcm", url, "--name", "sim_bridge", "--max-rtf", "2"});
  const pid_t ctrl = rpc::test::spawn({rpc::test::bin("controller"), "--config", kRoot + "/config/controller/arm.yaml",
                                       "--input", "ground_truth", "--lcm", url, "--name", "controller"});
  ASSERT_TRUE(bridge > 0 && ctrl > 0);
  ASSERT_TRUE(rpc::test::pump_until(node, [&] { return last.manipulation_state == "Hold" && last.num_hands == 1; }, 30.0))
      << "the arm's controller did not reach Hold (" << last.manipulation_state << ")";
  std::string out;
  const double x = 0.60, y = 0.10, z = 0.45;
  EXPECT_EQ(run_send(url, {"hand", "ee", "world", "0.60", "0.10", "0.45", "1.0"}, node, &out), 0) << out;
  EXPECT_NE(out.find("ACCEPTED"), std::string::npos) << out;
  EXPECT_TRUE(last.last_teleop_accepted);
  const int64_t t_sent = last.utime;
  ASSERT_TRUE(rpc::test::pump_until(node, [&] { return last.utime > t_sent + 2500000; }, 30.0));
  const double err = std::hypot(last.hand_pos[0][0] - x, last.hand_pos[0][1] - y, last.hand_pos[0][2] - z);
  const double target_err =
      std::hypot(last.hand_target_pos[0][0] - x, last.hand_target_pos[0][1] - y, last.hand_target_pos[0][2] - z);
  std::printf("[teleop] rpc_send hand ee world %.2f %.2f %.2f 1.0: %s; target off by %.2g m, hand %.1f mm away 2.5 s later\n",
              x, y, z, out.substr(0, out.find('\n', out.find("ack"))).c_str(), target_err, 1e3 * err);
  EXPECT_LT(target_err, 1e-9);
  EXPECT_LT(err, 0.01) << "the hand reached the commanded point";
  // The controller refuses an unknown hand (acknowledged as refused: exit 1) ...
  EXPECT_EQ(run_send(url, {"hand", "left_paw", "world", "0", "0", "0"}, node, &out), 1) << out;
  EXPECT_NE(out.find("REFUSED"), std::string::npos) << out;
  EXPECT_NE(out.find("no such hand"), std::string::npos) << out;
  // ... and the parser a malformed line before anything is sent (exit 2).
  EXPECT_EQ(run_send(url, {"hand", "ee", "base", "0", "0", "0"}, node, &out), 2) << out;
  for (pid_t p : {ctrl, bridge}) {
    ::kill(p, SIGTERM);
    if (rpc::test::wait_for(p, 10.0) == -1) rpc::test::kill_and_reap(p);
  }
}

}  // namespace
