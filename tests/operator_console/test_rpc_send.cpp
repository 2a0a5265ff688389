// rpc_send over real udpm LCM: each form publishes exactly one message with
// the right fields on the right channel; a refused line publishes nothing and
// exits 2; --wait-ack exits 0 / 1 / 3 for accepted / refused / no ack, with
// the acknowledgement coming from a fake controller in the test.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include "../runtime/test_helpers.hpp"
#include "lcm_pump.hpp"
#include "rpc/controller_status_t.hpp"
#include "rpc/estop_t.hpp"
#include "rpc/operator_command_t.hpp"
#include "rpc/task_gains_t.hpp"

namespace {

using rpc::test::LcmNode;
using rpc::test::RxInfo;

struct Bus {
  explicit Bus(int salt) : url(rpc::test::unique_udpm_url(salt)), node(url) {
    node.subscribe<rpc::operator_command_t>(
        "OPERATOR", [this](const rpc::operator_command_t& m, const RxInfo&) { ops.push_back(m); });
    node.subscribe<rpc::task_gains_t>(
        "GAINS", [this](const rpc::task_gains_t& m, const RxInfo&) { gains.push_back(m); });
    node.subscribe<rpc::estop_t>(
        "ESTOP", [this](const rpc::estop_t& m, const RxInfo&) { estops.push_back(m); });
  }
  std::size_t total() const { return ops.size() + gains.size() + estops.size(); }

  /// Runs rpc_send with `words`, pumping LCM (and calling `on_pump`) until it exits.
  int send(
      const std::vector<std::string>& words, std::string* output = nullptr,
      const std::function<void()>& on_pump = [] {}) {
    std::vector<std::string> args = {rpc::test::bin("rpc_send"), "--lcm", url};
    args.insert(args.end(), words.begin(), words.end());
    const std::string log = testing::TempDir() + "/rpc_send_" + std::to_string(::getpid()) + ".log";
    std::remove(log.c_str());
    const pid_t pid = rpc::test::spawn_logged(args, log);
    EXPECT_GT(pid, 0);
    int status = -1;
    rpc::test::pump_until(
        node,
        [&] {
          on_pump();
          return ::waitpid(pid, &status, WNOHANG) == pid;
        },
        20.0);
    rpc::test::pump_for(node, 0.2);  // late datagrams
    if (output != nullptr) *output = rpc::test::read_text(log);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  std::string url;
  LcmNode node;
  std::vector<rpc::operator_command_t> ops;
  std::vector<rpc::task_gains_t> gains;
  std::vector<rpc::estop_t> estops;
};

TEST(RpcSend, PublishesExactlyTheCommandsMessage) {
  Bus bus(401);
  std::string out;
  ASSERT_EQ(bus.send({"walk-forward"}, &out), 0) << out;
  ASSERT_EQ(bus.ops.size(), 1u);
  EXPECT_EQ(bus.total(), 1u);
  EXPECT_EQ(bus.ops[0].command, "walk-forward");
  EXPECT_EQ(bus.ops[0].source, "rpc_send");
  EXPECT_EQ(bus.ops[0].num_values, 0);
  EXPECT_GT(bus.ops[0].command_id, 0);
  EXPECT_NE(out.find("sent #" + std::to_string(bus.ops[0].command_id) + " OPERATOR walk-forward"),
            std::string::npos)
      << out;

  ASSERT_EQ(bus.send({"mpc-yaw-up"}), 0);
  ASSERT_EQ(bus.ops.size(), 2u);
  EXPECT_EQ(bus.ops[1].values, (std::vector<double>{0.0, 0.0, 0.1}));
  EXPECT_NE(bus.ops[1].command_id, bus.ops[0].command_id) << "two runs must not reuse an id";
}

TEST(RpcSend, GainsLine) {
  Bus bus(402);
  ASSERT_EQ(bus.send({"set", "com.kp", "40", "41", "42", "ramp", "0.5"}), 0);
  ASSERT_EQ(bus.gains.size(), 1u);
  EXPECT_EQ(bus.total(), 1u);
  const auto& g = bus.gains[0];
  EXPECT_EQ(g.task, "com");
  EXPECT_EQ(g.field, "kp");
  EXPECT_EQ(g.num_values, 3);
  EXPECT_EQ(g.values, (std::vector<double>{40, 41, 42}));
  EXPECT_DOUBLE_EQ(g.ramp_time, 0.5);
  EXPECT_GT(g.request_id, 0);
}

TEST(RpcSend, EstopAndRelease) {
  Bus bus(403);
  ASSERT_EQ(bus.send({"estop"}), 0);
  ASSERT_EQ(bus.send({"estop-release"}), 0);
  ASSERT_EQ(bus.estops.size(), 2u);
  EXPECT_EQ(bus.total(), 2u);
  EXPECT_TRUE(bus.estops[0].engaged);
  EXPECT_FALSE(bus.estops[1].engaged);
  EXPECT_EQ(bus.estops[0].source, "rpc_send");
}

TEST(RpcSend, RefusedLinesPublishNothing) {
  Bus bus(404);
  for (const std::vector<std::string>& words :
       std::vector<std::vector<std::string>>{{"fly"},
                                             {"set", "com.kp", "9000"},
                                             {"set", "com.kx", "1"},
                                             {"set", "com.kp"},
                                             {"walk-forward", "now"}}) {
    std::string out;
    EXPECT_EQ(bus.send(words, &out), 2) << words[0];
    EXPECT_NE(out.find("refused:"), std::string::npos) << out;
  }
  std::string out;
  bus.send({"set", "com.kp", "9000"}, &out);
  EXPECT_NE(out.find("9000 is outside [0, 5000]"), std::string::npos) << out;
  EXPECT_EQ(bus.total(), 0u);
}

TEST(RpcSend, WaitAckAcceptedRefusedAndTimeout) {
  Bus bus(405);
  // A fake controller: acknowledges every OPERATOR / GAINS it sees.
  bool accept = true;
  std::size_t answered_ops = 0, answered_gains = 0;
  auto controller = [&] {
    rpc::controller_status_t s{};
    bool due = false;
    if (bus.ops.size() > answered_ops) {
      s.last_operator_id = bus.ops[answered_ops++].command_id;
      s.last_operator_accepted = accept;
      s.last_operator_reason = accept ? "stepping" : "not in Balance";
      due = true;
    }
    if (bus.gains.size() > answered_gains) {
      s.last_gains_request_id = bus.gains[answered_gains++].request_id;
      s.last_gains_ok = accept;
      s.last_gains_reply = "com.kp = 40";
      due = true;
    }
    if (due) bus.node.publish("CONTROLLER_STATUS", s);
  };
  std::string out;
  EXPECT_EQ(bus.send({"--wait-ack", "walk-forward"}, &out, controller), 0) << out;
  EXPECT_NE(out.find("ACCEPTED: stepping"), std::string::npos) << out;
  EXPECT_EQ(bus.send({"--wait-ack", "set", "com.kp", "40"}, &out, controller), 0) << out;
  EXPECT_NE(out.find("ACCEPTED: com.kp = 40"), std::string::npos) << out;
  accept = false;
  EXPECT_EQ(bus.send({"balance", "--wait-ack"}, &out, controller), 1)
      << out << "(options may follow the command)";
  EXPECT_NE(out.find("REFUSED: not in Balance"), std::string::npos) << out;
  // Nobody answers: exit 3 after the timeout.
  EXPECT_EQ(bus.send({"--wait-ack", "--timeout", "0.5", "sway"}, &out), 3) << out;
  EXPECT_NE(out.find("no acknowledgement"), std::string::npos) << out;
  EXPECT_EQ(bus.send({"--timeout", "soon", "sway"}, &out), 2) << out;
  EXPECT_NE(out.find("--timeout: expected seconds"), std::string::npos) << out;
  EXPECT_EQ(bus.ops.size(), 3u) << "a usage error publishes nothing";
}

}  // namespace
