// E-stop end to end: a real sim_bridge (7-DoF arm, MuJoCo, lockstep) held by
// rpc_pd_hold; the e-stop key of the console (in tmux) puts SENSORS.bridge_mode
// in MODE_ESTOP and the screen shows it; R then y releases it back to
// MODE_NORMAL. Then the same through rpc_send --wait-ack estop / estop-release.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include "../runtime/test_helpers.hpp"
#include "lcm_pump.hpp"
#include "rpc/sensors_t.hpp"
#include "tmux_session.hpp"

namespace {

using rpc::test::LcmNode;
using rpc::test::RxInfo;
using rpc::test::TmuxSession;

const std::string kRoot = RPC_SOURCE_DIR;

class Processes {
 public:
  explicit Processes(const std::string& url) {
    bridge_ = rpc::test::spawn({rpc::test::bin("sim_bridge"), "--config",
                                kRoot + "/config/sim/arm_mujoco.yaml", "--lcm", url, "--name",
                                "sim_bridge"});
    hold_ =
        rpc::test::spawn({rpc::test::bin("rpc_pd_hold"), "--lcm", url, "--kp", "100", "--kd", "5"});
  }
  ~Processes() {
    for (pid_t p : {hold_, bridge_}) {
      if (p <= 0) continue;
      ::kill(p, SIGTERM);
      if (rpc::test::wait_for(p, 10.0) == -1) rpc::test::kill_and_reap(p);
    }
  }
  bool ok() const { return bridge_ > 0 && hold_ > 0; }

 private:
  pid_t bridge_ = -1;
  pid_t hold_ = -1;
};

int run_send(const std::string& url, const std::vector<std::string>& words, LcmNode& node,
             std::string* out) {
  std::vector<std::string> args = {rpc::test::bin("rpc_send"), "--lcm", url};
  args.insert(args.end(), words.begin(), words.end());
  const std::string log = testing::TempDir() + "/estop_send_" + std::to_string(::getpid()) + ".log";
  std::remove(log.c_str());
  const pid_t pid = rpc::test::spawn_logged(args, log);
  int status = -1;
  rpc::test::pump_until(
      node, [&] { return ::waitpid(pid, &status, WNOHANG) == pid; }, 20.0);
  *out = rpc::test::read_text(log);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(EstopEndToEnd, ConsoleKeyAndRpcSendReachTheSimBridge) {
  const std::string url = rpc::test::unique_udpm_url(601);
  LcmNode node(url);
  int8_t mode = -1;
  int64_t sensors = 0;
  node.subscribe<rpc::sensors_t>("SENSORS", [&](const rpc::sensors_t& s, const RxInfo&) {
    mode = s.bridge_mode;
    ++sensors;
  });
  Processes procs(url);
  ASSERT_TRUE(procs.ok());
  auto mode_becomes = [&](int8_t want, double timeout_s) {
    // The mode must hold for a few ticks, not just flicker past.
    int64_t since = -1;
    return rpc::test::pump_until(
        node,
        [&] {
          if (mode != want)
            since = -1;
          else if (since < 0)
            since = sensors;
          return since >= 0 && sensors - since >= 20;
        },
        timeout_s);
  };
  ASSERT_TRUE(mode_becomes(rpc::sensors_t::MODE_NORMAL, 30.0))
      << "sim_bridge + pd_hold never reached NORMAL";

  {
    TmuxSession tmux("rpc_estop_test",
                     "exec " + rpc::test::bin("rpc_console") + " --lcm " + TmuxSession::quote(url));
    ASSERT_TRUE(tmux.ok());
    auto shows = [&](const std::string& text) {
      return rpc::test::pump_until(
          node, [&] { return tmux.capture().find(text) != std::string::npos; }, 10.0);
    };
    ASSERT_TRUE(shows("BRIDGE: NORMAL")) << tmux.capture();
    tmux.key("Space");
    ASSERT_TRUE(mode_becomes(rpc::sensors_t::MODE_ESTOP, 10.0))
        << "the e-stop key must reach the bridge";
    EXPECT_TRUE(shows("BRIDGE: E-STOP")) << tmux.capture();
    EXPECT_TRUE(shows("sim_bridge           DEGRADED")) << tmux.capture();
    tmux.type("R");
    tmux.type("n");  // not a confirmation
    rpc::test::pump_for(node, 0.5);
    EXPECT_EQ(mode, +rpc::sensors_t::MODE_ESTOP)
        << "the e-stop is latched until an explicit release";
    tmux.type("R");
    tmux.type("y");
    ASSERT_TRUE(mode_becomes(rpc::sensors_t::MODE_NORMAL, 10.0)) << "R y must release the e-stop";
    EXPECT_TRUE(shows("BRIDGE: NORMAL")) << tmux.capture();
  }

  std::string out;
  EXPECT_EQ(run_send(url, {"--wait-ack", "estop"}, node, &out), 0) << out;
  EXPECT_NE(out.find("ACCEPTED: bridge mode E-STOP"), std::string::npos) << out;
  EXPECT_TRUE(mode_becomes(rpc::sensors_t::MODE_ESTOP, 5.0));
  EXPECT_EQ(run_send(url, {"--wait-ack", "estop-release"}, node, &out), 0) << out;
  EXPECT_TRUE(mode_becomes(rpc::sensors_t::MODE_NORMAL, 5.0));
}

}  // namespace
