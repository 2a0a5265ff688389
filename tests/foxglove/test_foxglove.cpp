// rpc_foxglove (issue 16) against a running humanoid (MuJoCo lockstep paced at real time, KF
// estimator, IHWBC; the launch signs and verifies commands with a key of its own), through
// @foxglove/ws-protocol's FoxgloveClient (web/tools/foxglove_check.mjs, Node's WebSocket):
//   - STATE, CONTROLLER_STATUS and /tf are advertised (json / jsonschema;
//   foxglove.FrameTransforms);
//   - STATE decodes, the base stands 0.5-1.0 m high, at most the rate limit (30 Hz) of a 1 kHz
//     channel;
//   - /tf: world -> the root link at STATE's base pose, and the links below;
//   - the task gains as parameters; setParameters on com.kp publishes a signed GAINS that the
//     controller (verifying) acknowledges in CONTROLLER_STATUS, and getParameters reads it back;
//     a value outside the console's limits is refused and changes nothing;
//   - malformed client messages are answered with warnings and the server keeps serving.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>

#include "../runtime/test_helpers.hpp"
#include "rpc/schema/json.hpp"

namespace {

using rpc::schema::Json;
const std::string kRoot = RPC_SOURCE_DIR;

TEST(Foxglove, ChannelsTransformsAndGainsThroughTheFoxgloveClient) {
  ASSERT_EQ(::access((kRoot + "/web/node_modules/@foxglove/ws-protocol").c_str(), F_OK), 0)
      << "npm ci --prefix web";
  const std::string dir = testing::TempDir() + "/test_foxglove_" + std::to_string(::getpid());
  ASSERT_EQ(::mkdir(dir.c_str(), 0700), 0);
  const std::string key = dir + "/auth.key";
  {
    std::ifstream rnd("/dev/urandom", std::ios::binary);
    char k[32];
    rnd.read(k, sizeof(k));
    std::ofstream(key, std::ios::binary).write(k, sizeof(k));
    ASSERT_EQ(::chmod(key.c_str(), 0600), 0);
    std::ofstream(dir + "/humanoid_foxglove.yaml")
        << "description: \"foxglove test: humanoid, MuJoCo lockstep paced at real time, KF "
           "estimator, IHWBC, "
           "signed commands\"\n"
        << "auth: {key: " << key << "}\n"
        << "processes:\n"
        << "  - {name: sim_bridge, exec: sim_bridge, args: [--config, "
           "config/sim/humanoid_mujoco.yaml, --max-rtf, \"1\"]}\n"
        << "  - {name: estimator, exec: estimator, args: [--config, "
           "config/estimator/humanoid.yaml]}\n"
        << "  - {name: controller, exec: controller, args: [--config, "
           "config/controller/humanoid.yaml]}\n";
  }
  const std::string url = rpc::test::unique_udpm_url(977);
  const int port = 19000 + ::getpid() % 1000;
  const pid_t sup = rpc::test::spawn({rpc::test::bin("rpc_supervisor"), "up", "humanoid_foxglove",
                                      "--launch-dir", dir, "--lcm", url, "--duration", "60"});
  const pid_t fox = rpc::test::spawn({rpc::test::bin("rpc_foxglove"), "--port",
                                      std::to_string(port), "--lcm", url, "--auth-key", key});
  int code = -1;
  const std::string out = rpc::test::run_capture(
      "cd " + kRoot + "/web && timeout 60 node --experimental-websocket " +
          "tools/foxglove_check.mjs ws://127.0.0.1:" + std::to_string(port) + " com.kp 120",
      &code);
  ::kill(fox, SIGINT);
  const int fox_status = rpc::test::wait_for(fox, 5.0);
  ::kill(sup, SIGINT);
  rpc::test::wait_for(sup, 30.0);
  std::remove(key.c_str());
  std::remove((dir + "/humanoid_foxglove.yaml").c_str());
  ::rmdir(dir.c_str());
  EXPECT_EQ(code, 0) << out;
  EXPECT_TRUE(WIFEXITED(fox_status) && WEXITSTATUS(fox_status) == 0)
      << "rpc_foxglove stops cleanly on SIGINT";
  const auto at = out.rfind("{\"ok\"");
  ASSERT_NE(at, std::string::npos) << out;
  const Json r = Json::parse(out.substr(at, out.find('\n', at) - at));
  ASSERT_TRUE(r["ok"].get<bool>()) << r.dump(1);
  EXPECT_TRUE(r["errors"].empty()) << r["errors"].dump();

  const Json& st = r["state"];
  const Json& tf = r["tf"];
  const Json& p = r["params"];
  const Json& ack = r["ack"];
  std::printf(
      "[foxglove] %d channels advertised; STATE %s (%s, %s), %d messages, %.1f Hz over 1 s, base z "
      "%s\n",
      r["channels"]["count"].get<int>(),
      r["channels"]["state"]["schemaName"].get<std::string>().c_str(),
      r["channels"]["state"]["encoding"].get<std::string>().c_str(),
      r["channels"]["state"]["schemaEncoding"].get<std::string>().c_str(), st["count"].get<int>(),
      st["rate_hz"].get<double>(), st["base_z"].dump().c_str());
  std::printf(
      "[foxglove] /tf: %d transforms, world -> %s z %.4f (STATE %.4f), |q| %.6f, first %s\n",
      tf["count"].get<int>(), tf["root_child"].get<std::string>().c_str(),
      tf["root_z"].get<double>(), tf["state_z"].get<double>(), tf["quat_norm"].get<double>(),
      tf["frames"].dump().c_str());
  std::printf("[foxglove] /tf chain: l_foot_contact at %s, r_foot_contact at %s (world)\n",
              tf["feet"]["l_foot_contact"].dump().c_str(),
              tf["feet"]["r_foot_contact"].dump().c_str());
  std::printf(
      "[foxglove] %d parameters; %s before %s, set reply %s, after %s; controller ack id %d ok %d "
      "\"%s\" at %.1f s\n",
      p["count"].get<int>(), p["before"]["name"].get<std::string>().c_str(),
      p["before"]["value"].dump().c_str(), p["set_reply"].dump().c_str(),
      p["after"]["value"].dump().c_str(), ack["request_id"].get<int>(),
      ack["ok"].get<bool>() ? 1 : 0, ack["reply"].get<std::string>().c_str(),
      ack["after_s"].get<double>());
  std::printf(
      "[foxglove] refused -5: reply %s, status %s; bad input: %d warnings; check took %.1f s\n",
      p["refused"]["reply"]["value"].dump().c_str(), p["refused"]["status"].dump().c_str(),
      r["bad"]["statuses_after"].get<int>(), r["elapsed_s"].get<double>());

  // Channels and schemas.
  const auto& caps = r["server"]["capabilities"];
  EXPECT_NE(std::find(caps.begin(), caps.end(), "parameters"), caps.end());
  EXPECT_EQ(r["channels"]["state"]["encoding"], "json");
  EXPECT_EQ(r["channels"]["state"]["schemaName"], "rpc.state_t");
  EXPECT_EQ(r["channels"]["state"]["schemaEncoding"], "jsonschema");
  EXPECT_TRUE(r["channels"]["state"]["schema_has_base_pos"].get<bool>());
  EXPECT_EQ(r["channels"]["tf"]["schemaName"], "foxglove.FrameTransforms");
  // STATE: standing, rate-limited (a 1 kHz channel at 30 Hz: margin for timer jitter).
  ASSERT_GE(st["base_z"].size(), 5u);
  for (const auto& z : st["base_z"]) {
    EXPECT_GT(z.get<double>(), 0.5);
    EXPECT_LT(z.get<double>(), 1.0);
  }
  EXPECT_GT(st["rate_hz"].get<double>(), 15.0);
  EXPECT_LT(st["rate_hz"].get<double>(), 36.0);
  // /tf: world -> root at the base pose, and the links.
  EXPECT_EQ(tf["root_child"], "pelvis");
  EXPECT_NEAR(tf["root_z"].get<double>(), tf["state_z"].get<double>(), 0.02);
  EXPECT_NEAR(tf["quat_norm"].get<double>(), 1.0, 1e-6);
  EXPECT_GT(tf["count"].get<int>(), 20) << "the links too";
  // The links' kinematics: composed up the /tf chain, the soles stand on the ground, one each side.
  const Json& lf = tf["feet"]["l_foot_contact"];
  const Json& rf = tf["feet"]["r_foot_contact"];
  ASSERT_TRUE(lf.is_array() && rf.is_array()) << tf.dump();
  EXPECT_NEAR(lf[2].get<double>(), 0.0, 0.02);
  EXPECT_NEAR(rf[2].get<double>(), 0.0, 0.02);
  EXPECT_GT(lf[1].get<double>() - rf[1].get<double>(), 0.1) << "left foot on the left";
  // Gains: set, acknowledged by the controller (which verifies the signature), read back.
  EXPECT_GT(p["count"].get<int>(), 10);
  EXPECT_EQ(p["before"]["value"], Json({100.0, 100.0, 100.0})) << "config/controller/humanoid.yaml";
  EXPECT_EQ(p["set_reply"][0]["value"], Json({120.0, 120.0, 120.0}));
  EXPECT_TRUE(ack["ok"].get<bool>());
  EXPECT_EQ(ack["reply"].get<std::string>().rfind("com.kp = 120 120 120", 0), 0u) << ack.dump();
  EXPECT_EQ(p["after"]["value"], Json({120.0, 120.0, 120.0}));
  // Refused by the console's limits: nothing sent, the value as it was.
  EXPECT_EQ(p["refused"]["reply"]["value"], Json({120.0, 120.0, 120.0}));
  EXPECT_FALSE(p["refused"]["status"].empty());
  EXPECT_EQ(p["refused"]["controller_id"], ack["request_id"]) << "no new GAINS";
  // Bad input: each answered with a warning, and the server kept serving (the parameters above).
  EXPECT_GE(r["bad"]["statuses_after"].get<int>(), 5);
}

}  // namespace
