// Reproducibility of the whole stack (issue 13): the humanoid walks on the KF estimator with a
// scripted hand target, gain change, walk command and push, in lockstep. The bridge's digest (every
// SENSORS it published and every JOINT_COMMAND it accepted, byte for byte) is the same
//   - from run to run with the processes over LCM, and
//   - with the same nodes in one process over the in-memory bus (rpc up --in-process),
// because every event names the robot time at which it takes effect.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>
#include <map>
#include <string>

#include "../runtime/test_helpers.hpp"

namespace {

const std::string kRoot = RPC_SOURCE_DIR;

std::string write_launch(const std::string& dir, const std::string& digest) {
  ::mkdir(dir.c_str(), 0755);
  std::ofstream(dir + "/determinism.yaml")
      << "description: humanoid walking on the KF estimator with scripted events (determinism test)\n"
         "processes:\n"
         "  - {name: sim_bridge, exec: sim_bridge, args: [--config, config/sim/humanoid_mujoco.yaml, --digest, "
      << digest
      << "]}\n"
         "  - {name: estimator, exec: estimator, args: [--config, config/estimator/humanoid.yaml]}\n"
         "  - {name: planner, exec: planner, args: [--config, config/planner/humanoid.yaml]}\n"
         "  - {name: controller, exec: controller, args: [--config, config/controller/humanoid.yaml]}\n"
         "  - {name: scenario, exec: rpc_scenario, args: [--script, tests/process/scripts/determinism.yaml], role: "
         "scenario}\n";
  return "determinism";
}

std::map<std::string, std::string> run(int salt, bool in_process) {
  const std::string tag = std::to_string(::getpid()) + "_" + std::to_string(salt);
  const std::string dir = testing::TempDir() + "/det_" + tag;
  const std::string digest = dir + "_digest.txt";
  std::vector<std::string> args{rpc::test::bin("rpc_supervisor"), "up", write_launch(dir, digest), "--launch-dir", dir,
                                "--lcm", rpc::test::unique_udpm_url(salt)};
  if (in_process) args.push_back("--in-process");
  const pid_t pid = rpc::test::spawn(args);
  const int st = rpc::test::wait_for(pid, 300.0);
  if (st == -1) rpc::test::kill_and_reap(pid);
  EXPECT_TRUE(st != -1 && WIFEXITED(st) && WEXITSTATUS(st) == 0) << (in_process ? "in-process" : "multi-process")
                                                                 << " run failed (fell?)";
  std::map<std::string, std::string> out;
  std::ifstream in(digest);
  std::string line;
  while (std::getline(in, line)) {
    const auto colon = line.find(": ");
    if (colon != std::string::npos) out[line.substr(0, colon)] = line.substr(colon + 2);
  }
  std::remove(digest.c_str());
  return out;
}

// Ticks of the scenario (5 s at 1 kHz): every run steps at least these; what comes after the
// scenario ended (until the supervisor stopped the bridge) depends on wall time.
constexpr int kTicks = 5000;

// First tick whose cumulative SENSORS / JOINT_COMMAND digests differ ("none").
std::string first_difference(const std::map<std::string, std::string>& a, const std::map<std::string, std::string>& b) {
  for (int k = 1; k <= kTicks; ++k) {
    const std::string key = "tick " + std::to_string(k);
    if (a.count(key) == 0 || b.count(key) == 0) return key + " (missing)";
    if (a.at(key) != b.at(key)) return key;
  }
  return "none";
}

}  // namespace

TEST(Determinism, SameBytesFromRunToRunAndInOneProcess) {
  const auto mp1 = run(61, false);
  const auto mp2 = run(62, false);
  const auto ip1 = run(63, true);
  const auto ip2 = run(64, true);
  for (const auto* d : {&mp1, &mp2, &ip1, &ip2}) {
    ASSERT_FALSE(d->empty()) << "a run wrote no digest";
    EXPECT_GE(std::stoll(d->at("ticks")), kTicks);
    EXPECT_EQ(d->at("lockstep_timeouts"), "0");
  }
  const std::string last = "tick " + std::to_string(kTicks);
  EXPECT_EQ(first_difference(mp1, mp2), "none") << "two multi-process runs";
  EXPECT_EQ(first_difference(ip1, ip2), "none") << "two in-process runs";
  EXPECT_EQ(first_difference(mp1, ip1), "none") << "multi-process vs in-process";
  std::printf("[determinism] tick %d, SENSORS / JOINT_COMMAND digests: multi-process %s | %s, in-process %s | %s\n",
              kTicks, mp1.at(last).c_str(), mp2.at(last).c_str(), ip1.at(last).c_str(), ip2.at(last).c_str());
}
