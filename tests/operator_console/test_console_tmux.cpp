// rpc_console in a detached tmux pane (120 x 40), driven by tmux send-keys:
// keys and command lines publish the right OPERATOR / GAINS / ESTOP messages
// (received here over udpm), refused lines publish nothing and show their
// reason on screen, a fake CONTROLLER_STATUS acknowledging the console's ids
// appears on screen, a PROCESS_STATUS that stops arriving is shown STALE, and
// the console publishes its own PROCESS_STATUS as "operator_console".
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "../runtime/test_helpers.hpp"
#include "lcm_pump.hpp"
#include "rpc/controller_status_t.hpp"
#include "rpc/estop_t.hpp"
#include "rpc/operator_command_t.hpp"
#include "rpc/process_status_t.hpp"
#include "rpc/task_gains_t.hpp"
#include "tmux_session.hpp"

namespace {

using rpc::test::LcmNode;
using rpc::test::RxInfo;
using rpc::test::TmuxSession;

class ConsoleInTmux : public ::testing::Test {
 protected:
  ConsoleInTmux()
      : url_(rpc::test::unique_udpm_url(501)),
        node_(url_),
        tmux_("rpc_console_test",
              "exec " + rpc::test::bin("rpc_console") + " --lcm " + TmuxSession::quote(url_)) {
    node_.subscribe<rpc::operator_command_t>(
        "OPERATOR", [this](const rpc::operator_command_t& m, const RxInfo&) { ops_.push_back(m); });
    node_.subscribe<rpc::task_gains_t>(
        "GAINS", [this](const rpc::task_gains_t& m, const RxInfo&) { gains_.push_back(m); });
    node_.subscribe<rpc::estop_t>(
        "ESTOP", [this](const rpc::estop_t& m, const RxInfo&) { estops_.push_back(m); });
    node_.subscribe<rpc::process_status_t>(
        "PROCESS_STATUS", [this](const rpc::process_status_t& m, const RxInfo&) {
          if (m.name == "operator_console") ++console_status_;
          if (m.name == "operator_console" && m.state == rpc::process_status_t::STATE_STOPPING)
            ++stopping_;
        });
  }

  /// Pumps LCM until the screen shows `text` (the pane is polled every 50 ms).
  bool screen_shows(const std::string& text, double timeout_s = 5.0) {
    return rpc::test::pump_until(
        node_, [&] { return tmux_.capture().find(text) != std::string::npos; }, timeout_s);
  }
  bool wait_ops(std::size_t n) {
    return rpc::test::pump_until(
        node_, [&] { return ops_.size() >= n; }, 5.0);
  }

  std::string url_;
  LcmNode node_;
  TmuxSession tmux_;
  std::vector<rpc::operator_command_t> ops_;
  std::vector<rpc::task_gains_t> gains_;
  std::vector<rpc::estop_t> estops_;
  int console_status_ = 0;
  int stopping_ = 0;
};

TEST_F(ConsoleInTmux, KeysLinesAcksAndRefusals) {
  ASSERT_TRUE(tmux_.ok()) << "tmux could not start";
  ASSERT_TRUE(screen_shows("RPC operator console", 10.0)) << tmux_.capture();
  ASSERT_TRUE(rpc::test::pump_until(
      node_, [&] { return console_status_ > 0; }, 5.0))
      << "the console publishes PROCESS_STATUS as operator_console";
  ASSERT_TRUE(screen_shows("operator_console     RUNNING")) << tmux_.capture();

  // Keys: 8 walk-forward, w mpc-vx-up.
  tmux_.type("8");
  ASSERT_TRUE(wait_ops(1)) << tmux_.capture();
  tmux_.type("w");
  ASSERT_TRUE(wait_ops(2)) << tmux_.capture();
  EXPECT_EQ(ops_[0].command, "walk-forward");
  EXPECT_EQ(ops_[0].source, "console");
  EXPECT_EQ(ops_[1].command, "mpc-vx-up");
  EXPECT_EQ(ops_[1].values, (std::vector<double>{0.05, 0.0, 0.0}));
  EXPECT_EQ(ops_[1].command_id, ops_[0].command_id + 1);

  // A fake controller acknowledges mpc-vx-up (by its command_id).
  rpc::controller_status_t s{};
  s.locomotion_state = "MpcLocomotion";
  s.manipulation_state = "TeleopHand";
  s.last_operator_id = ops_[1].command_id;
  s.last_operator_command = "mpc-vx-up";
  s.last_operator_accepted = true;
  s.last_operator_reason = "vx 0.05 m/s";
  node_.publish("CONTROLLER_STATUS", s);
  const std::string ack =
      "#" + std::to_string(ops_[1].command_id) + " OPERATOR mpc-vx-up -> ACCEPTED: vx 0.05 m/s";
  EXPECT_TRUE(screen_shows(ack)) << tmux_.capture();
  EXPECT_TRUE(screen_shows("locomotion: MpcLocomotion")) << tmux_.capture();

  // A refused gain line: the reason on screen, nothing on GAINS.
  tmux_.type(":set com.kp 9000");
  tmux_.key("Enter");
  EXPECT_TRUE(screen_shows("9000 is outside [0, 5000]")) << tmux_.capture();
  tmux_.type(":fly");
  tmux_.key("Enter");
  EXPECT_TRUE(screen_shows("unknown command 'fly'")) << tmux_.capture();

  // A good gain line, acknowledged with an error by the controller.
  tmux_.type(":set com.kp 40 40 40 ramp 0.5");
  tmux_.key("Enter");
  ASSERT_TRUE(rpc::test::pump_until(
      node_, [&] { return !gains_.empty(); }, 5.0))
      << tmux_.capture();
  EXPECT_EQ(gains_.size(), 1u) << "the refused line must not have been published";
  EXPECT_EQ(gains_[0].task, "com");
  EXPECT_EQ(gains_[0].field, "kp");
  EXPECT_EQ(gains_[0].values, (std::vector<double>{40, 40, 40}));
  EXPECT_DOUBLE_EQ(gains_[0].ramp_time, 0.5);
  s.last_gains_request_id = gains_[0].request_id;
  s.last_gains_ok = false;
  s.last_gains_reply = "no task 'com' in this controller";
  node_.publish("CONTROLLER_STATUS", s);
  EXPECT_TRUE(
      screen_shows("set com.kp 40 40 40 ramp 0.5 -> REFUSED: no task 'com' in this controller"))
      << tmux_.capture();

  // Typed command names go through the same table.
  tmux_.type(":gripper-close");
  tmux_.key("Enter");
  ASSERT_TRUE(wait_ops(3));
  EXPECT_EQ(ops_[2].command, "gripper-close");

  // E-stop on SPACE; release only after R then y (R then x cancels).
  tmux_.key("Space");
  ASSERT_TRUE(rpc::test::pump_until(
      node_, [&] { return estops_.size() >= 1; }, 5.0));
  EXPECT_TRUE(estops_[0].engaged);
  tmux_.type("R");
  EXPECT_TRUE(screen_shows("RELEASE E-STOP?")) << tmux_.capture();
  tmux_.type("x");
  EXPECT_TRUE(screen_shows("e-stop release cancelled")) << tmux_.capture();
  rpc::test::pump_for(node_, 0.3);
  EXPECT_EQ(estops_.size(), 1u) << "a cancelled release publishes nothing";
  tmux_.type("R");
  tmux_.type("y");
  ASSERT_TRUE(rpc::test::pump_until(
      node_, [&] { return estops_.size() >= 2; }, 5.0));
  EXPECT_FALSE(estops_[1].engaged);
  EXPECT_EQ(ops_.size(), 3u) << "no key in the release sequence sent an operator command";
}

TEST_F(ConsoleInTmux, SilentProcessTurnsStale) {
  ASSERT_TRUE(tmux_.ok());
  ASSERT_TRUE(screen_shows("RPC operator console", 10.0)) << tmux_.capture();
  rpc::process_status_t p{};
  p.name = "ghost_process";
  p.state = rpc::process_status_t::STATE_RUNNING;
  p.loop_rate_hz = 1000.0;
  node_.publish("PROCESS_STATUS", p);
  EXPECT_TRUE(screen_shows("ghost_process        RUNNING")) << tmux_.capture();
  EXPECT_TRUE(screen_shows("ghost_process        STALE", 5.0)) << tmux_.capture();
  // :quit leaves: the program closes its terminal (tmux marks the pane dead;
  // its exit status is not asserted, the tmux server sometimes reaps the child
  // seconds late under load) and its last PROCESS_STATUS says STOPPING.
  tmux_.type(":quit");
  tmux_.key("Enter");
  EXPECT_TRUE(rpc::test::pump_until(
      node_, [&] { return tmux_.pane_state().rfind("1", 0) == 0; }, 5.0))
      << tmux_.pane_state() << "\n"
      << tmux_.capture();
  EXPECT_TRUE(rpc::test::pump_until(
      node_, [&] { return stopping_ > 0; }, 3.0))
      << "the console's final PROCESS_STATUS (STOPPING) never arrived";
}

// `./rpc demo` started inside an existing tmux session: the console opens in a new pane, the
// supervisor runs in this one, and :quit in the console stops the supervisor (and so its
// processes) too. The demo launch is replaced by a heartbeat process (--launch-dir).
TEST(DemoInTmux, QuitInTheConsoleStopsTheSupervisor) {
  const std::string url = rpc::test::unique_udpm_url(502);
  const std::string dir = testing::TempDir() + "/demo_in_tmux_" + std::to_string(::getpid());
  ASSERT_EQ(std::system(("mkdir -p " + dir).c_str()), 0);
  {
    FILE* f = std::fopen((dir + "/humanoid_demo.yaml").c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fprintf(f, "description: stand-in for the demo\nprocesses:\n  - {name: beat, exec: rpc_heartbeat}\n");
    std::fclose(f);
  }
  LcmNode node(url);
  int beats = 0, stopping = 0;
  node.subscribe<rpc::process_status_t>("PROCESS_STATUS", [&](const rpc::process_status_t& m, const RxInfo&) {
    if (m.name != "beat") return;
    ++beats;
    if (m.state == rpc::process_status_t::STATE_STOPPING) ++stopping;
  });
  const std::string cmd = "RPC_NO_BOOTSTRAP=1 RPC_DEMO_VIZ=0 RPC_BUILD_DIR=" + TmuxSession::quote(std::string(RPC_BINARY_DIR)) + " " +
                          TmuxSession::quote(std::string(RPC_SOURCE_DIR) + "/rpc") + " demo --launch-dir " +
                          TmuxSession::quote(dir) + " --lcm " + TmuxSession::quote(url);
  TmuxSession tmux("rpc_demo_in_tmux", cmd);
  ASSERT_TRUE(tmux.ok());
  ASSERT_TRUE(rpc::test::pump_until(node, [&] { return beats > 0 && tmux.panes() == 2; }, 20.0))
      << "panes " << tmux.panes() << "\n" << tmux.capture("main.0");
  ASSERT_TRUE(tmux.wait_for_text("RPC operator console", 10.0, "main.1")) << tmux.capture("main.1");
  tmux.type(":quit", "main.1");
  tmux.key("Enter", "main.1");
  EXPECT_TRUE(rpc::test::pump_until(node, [&] { return stopping > 0; }, 10.0))
      << "the heartbeat was not stopped\n" << tmux.capture("main.0");
  // The supervisor's pane is dead (its exit status is not asserted: the tmux server sometimes
  // reaps the child seconds late); the STOPPING above says it stopped its process in order.
  EXPECT_TRUE(rpc::test::pump_until(node, [&] { return tmux.pane_state("main.0").rfind("1", 0) == 0; }, 10.0))
      << "the supervisor is still running: " << tmux.pane_state("main.0") << "\n" << tmux.capture("main.0");
  std::system(("rm -rf " + dir).c_str());
}

// `./rpc demo` without a terminal (no tmux): it starts the 3D viewer, prints its address, the
// viewer serves the page, and it ends with the demo's supervisor (the shell became the
// supervisor; the viewer runs --exit-with-parent). The launch is the heartbeat stand-in.
TEST(Demo, StartsTheViewerAndPrintsItsAddress) {
  const std::string url = rpc::test::unique_udpm_url(503);
  const std::string dir = testing::TempDir() + "/demo_viz_" + std::to_string(::getpid());
  ASSERT_EQ(std::system(("mkdir -p " + dir).c_str()), 0);
  {
    FILE* f = std::fopen((dir + "/humanoid_demo.yaml").c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fprintf(f, "description: stand-in for the demo\nprocesses:\n  - {name: beat, exec: rpc_heartbeat}\n");
    std::fclose(f);
  }
  const int port = 19000 + ::getpid() % 1000;
  const std::string out = dir + "/demo.out";
  // `sh -c 'exec ...'` so that the pid we get is the rpc script's, which becomes the supervisor.
  const pid_t demo = rpc::test::spawn(
      {"/bin/sh", "-c",
       "exec env RPC_NO_BOOTSTRAP=1 RPC_BUILD_DIR=" + TmuxSession::quote(std::string(RPC_BINARY_DIR)) +
           " RPC_VIZ_PORT=" + std::to_string(port) + " " + TmuxSession::quote(std::string(RPC_SOURCE_DIR) + "/rpc") +
           " demo --launch-dir " + TmuxSession::quote(dir) + " --lcm " + TmuxSession::quote(url) + " < /dev/null > " +
           TmuxSession::quote(out) + " 2>&1"});
  ASSERT_GT(demo, 0);
  const std::string address = "http://localhost:" + std::to_string(port) + "/";
  auto printed = [&] {
    int code = -1;
    return rpc::test::run_capture("cat " + TmuxSession::quote(out), &code).find("viewer: " + address) !=
           std::string::npos;
  };
  auto page = [&] {  // the app's HTML over HTTP (bash's /dev/tcp: no HTTP client needed)
    int code = -1;
    return rpc::test::run_capture("timeout 2 bash -c 'exec 3<>/dev/tcp/127.0.0.1/" + std::to_string(port) +
                                      "; printf \"GET / HTTP/1.1\\r\\nHost: localhost\\r\\nConnection: close\\r\\n\\r\\n\" >&3; cat <&3' 2>/dev/null",
                                  &code);
  };
  bool ok = false;
  for (int i = 0; i < 100 && !ok; ++i) {
    ok = printed() && page().find("200 OK") != std::string::npos;
    if (!ok) ::usleep(100000);
  }
  int cat_code = -1;
  EXPECT_TRUE(ok) << "no viewer address printed or no page served:\n"
                  << rpc::test::run_capture("cat " + TmuxSession::quote(out), &cat_code);
  ::kill(demo, SIGINT);  // Ctrl-C: the supervisor stops; the viewer follows
  const int st = rpc::test::wait_for(demo, 15.0);
  if (st == -1) rpc::test::kill_and_reap(demo);
  EXPECT_TRUE(st != -1 && WIFEXITED(st) && WEXITSTATUS(st) == 0) << "raw status " << st;
  bool gone = false;
  for (int i = 0; i < 50 && !gone; ++i) {
    gone = page().empty();
    if (!gone) ::usleep(100000);
  }
  EXPECT_TRUE(gone) << "the viewer outlived the demo";
  std::system(("rm -rf " + dir).c_str());
}

}  // namespace
