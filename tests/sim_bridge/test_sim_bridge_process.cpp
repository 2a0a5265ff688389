// sim_bridge as a real process over real udpm LCM: a 1000-tick lockstep run
// against a controller process loses no tick (the controller sees every seq,
// the bridge never steps without the tick's command); two runs give identical SENSORS
// streams; a NaN command and a stale command put the robot in damping and are
// counted in PROCESS_STATUS.
#include <gtest/gtest.h>

#include <fcntl.h>

#include <cmath>
#include <limits>
#include <fstream>
#include <map>
#include <sys/stat.h>

#include "../runtime/test_helpers.hpp"
#include "rpc/joint_command_t.hpp"
#include "rpc/process_status_t.hpp"
#include "../common/lcm_test_node.hpp"
#include "rpc/sensors_t.hpp"

namespace {

const std::string kRoot = RPC_SOURCE_DIR;

// A copy of tests/sim_bridge/launch/lockstep_pd_hold.yaml whose sim_bridge writes its digest
// (see rpc/bridge/bridge_node.hpp) to `digest`.
std::string launch_with_digest(const std::string& digest, const std::string& dir) {
  const std::string text =
      "description: sim_bridge (humanoid, MuJoCo, lockstep) against a PD-hold controller for 1000 ticks\n"
      "processes:\n"
      "  - {name: sim_bridge, exec: sim_bridge, args: [--config, config/sim/humanoid_mujoco.yaml, --digest, " +
      digest + "]}\n"
      "  - {name: pd_hold, exec: rpc_pd_hold, args: [--kp, '400', --kd, '8', --exit-after-ticks, '1000'], role: scenario}\n";
  ::mkdir(dir.c_str(), 0755);
  std::ofstream(dir + "/lockstep_digest.yaml") << text;
  return "lockstep_digest";
}

std::map<std::string, std::string> read_digest(const std::string& path) {
  std::map<std::string, std::string> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    const auto colon = line.find(": ");
    if (colon != std::string::npos) out[line.substr(0, colon)] = line.substr(colon + 2);
  }
  return out;
}

int run_supervised(const std::string& digest, int salt, bool in_process) {
  const std::string dir = testing::TempDir() + "/launch_" + std::to_string(::getpid()) + "_" + std::to_string(salt);
  const std::string launch = launch_with_digest(digest, dir);
  std::vector<std::string> args{rpc::test::bin("rpc_supervisor"), "up", launch, "--launch-dir", dir, "--lcm",
                                rpc::test::unique_udpm_url(salt)};
  if (in_process) args.push_back("--in-process");
  const pid_t pid = rpc::test::spawn(args);
  const int status = rpc::test::wait_for(pid, 120.0);
  if (status == -1) rpc::test::kill_and_reap(pid);
  return status;
}

}  // namespace

// No tick lost and reproducible, from the processes' own accounting (no observer that could drop
// a datagram): pd_hold (the scenario) exits 0 only if it saw SENSORS 1..1000 without a gap, and the
// bridge's digest says every tick was stepped on its own command (no lockstep timeout) and every
// SENSORS / JOINT_COMMAND byte was the same in two runs - and the same again with the nodes in one
// process over the in-memory bus.
TEST(SimBridgeProcess, LockstepLosesNoTickAndIsReproducible) {
  const std::string base = testing::TempDir() + "/digest_" + std::to_string(::getpid());
  std::map<std::string, std::string> d[3];
  for (int run = 0; run < 3; ++run) {
    const std::string path = base + "_" + std::to_string(run) + ".txt";
    const int st = run_supervised(path, 31 + run, run == 2);
    ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << "pd_hold saw a gap or run " << run << " failed";
    d[run] = read_digest(path);
    std::remove(path.c_str());
    ASSERT_FALSE(d[run].empty()) << "no digest from run " << run;
    EXPECT_GE(std::stoll(d[run]["ticks"]), 1000) << run;
    EXPECT_EQ(d[run]["lockstep_timeouts"], "0") << "a lockstep tick ran without its JOINT_COMMAND (run " << run << ")";
  }
  EXPECT_EQ(d[0]["sensors"], d[1]["sensors"]) << "two multi-process runs";
  EXPECT_EQ(d[0]["commands"], d[1]["commands"]);
  EXPECT_EQ(d[0]["tick 1000"], d[2]["tick 1000"]) << "multi-process vs in-process, tick 1000";
}

// A test controller over LCM: valid commands, then one with NaN, then valid, then stale ones
// (utime frozen). The bridge policy (lib/bridge/include/rpc/bridge/bridge_policy.hpp): the NaN
// command is rejected and counted in PROCESS_STATUS while the previous valid one stays in force;
// stale commands time out into damping.
TEST(SimBridgeProcess, NanIsRejectedAndStaleCommandsMeanDamping) {
  const std::string url = rpc::test::unique_udpm_url(33);
  const pid_t bridge = rpc::test::spawn({rpc::test::bin("sim_bridge"), "--config", kRoot + "/config/sim/arm_mujoco.yaml",
                                         "--lcm", url, "--name", "sim_bridge"});
  ASSERT_GT(bridge, 0);
  rpc::test::LcmNode node(url);
  auto& status = node.subscribe_latest<rpc::process_status_t>("PROCESS_STATUS");
  std::map<int64_t, int> mode_at;
  rpc::joint_command_t cmd{};
  bool init = false;
  int64_t frozen_utime = -1;
  node.subscribe<rpc::sensors_t>("SENSORS", [&](const rpc::sensors_t& s, const rpc::test::RxInfo&) {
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
  EXPECT_EQ(mode_at[101], +rpc::sensors_t::MODE_NORMAL) << "a NaN command is rejected: the previous one stays";
  EXPECT_EQ(mode_at[103], +rpc::sensors_t::MODE_NORMAL);
  EXPECT_EQ(mode_at[330], +rpc::sensors_t::MODE_NORMAL) << "30 ms stale: still within the 50 ms timeout";
  EXPECT_EQ(mode_at[360], +rpc::sensors_t::MODE_DAMPING) << "60 ms stale: command timeout";
  ASSERT_TRUE(status.has());
  EXPECT_EQ(status.get().name, "sim_bridge");
  EXPECT_GE(status.get().messages_rejected, 1);
  bool listed = false;  // the rejection is named by channel and reason
  for (int i = 0; i < status.get().num_rejections; ++i) {
    listed = listed || (status.get().rejection_channel[static_cast<std::size_t>(i)] == "JOINT_COMMAND" &&
                        status.get().rejection_reason[static_cast<std::size_t>(i)] == "invalid");
  }
  EXPECT_TRUE(listed);
}
