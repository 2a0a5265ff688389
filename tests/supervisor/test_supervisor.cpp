// The supervisor with real processes: a SIGKILLed process stops the rest and
// the supervisor exits non-zero naming it; Ctrl-C stops everything cleanly;
// unknown launches, bad launch files and missing binaries are refused before
// anything starts; --log records the run with lcm-logger.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <lcm/lcm-cpp.hpp>

#include <fstream>
#include <set>
#include <regex>
#include <sstream>

#include "../runtime/test_helpers.hpp"
#include "rpc/process_status_t.hpp"

namespace {

struct SupRun {
  pid_t pid = -1;
  std::string out_path;
  std::string output() const {
    std::ifstream f(out_path);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
  }
};

const std::string kLaunchDir = std::string(RPC_SOURCE_DIR) + "/tests/supervisor/launch";

SupRun start_supervisor(const std::vector<std::string>& extra, int salt) {
  SupRun r;
  r.out_path = testing::TempDir() + "/supervisor_" + std::to_string(::getpid()) + "_" + std::to_string(salt) + ".txt";
  std::vector<std::string> args{rpc::test::bin("rpc_supervisor")};
  args.insert(args.end(), extra.begin(), extra.end());
  args.insert(args.end(), {"--launch-dir", kLaunchDir, "--lcm", rpc::test::unique_udpm_url(salt)});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, r.out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  posix_spawn(&r.pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return r;
}

bool wait_output(const SupRun& r, const std::string& text, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (r.output().find(text) != std::string::npos) return true;
    usleep(20000);
  }
  return false;
}

pid_t pid_of(const std::string& out, const std::string& name) {
  std::smatch m;
  const std::regex re("started " + name + " +pid ([0-9]+)");
  return std::regex_search(out, m, re) ? static_cast<pid_t>(std::stoi(m[1])) : -1;
}

bool alive(pid_t pid) { return ::kill(pid, 0) == 0; }

}  // namespace

TEST(Supervisor, KilledProcessStopsTheRestAndIsNamed) {
  SupRun r = start_supervisor({"up", "two_heartbeats"}, 11);
  ASSERT_TRUE(wait_output(r, "all 2 processes running", 15.0)) << r.output();
  const pid_t alpha = pid_of(r.output(), "alpha");
  const pid_t beta = pid_of(r.output(), "beta");
  ASSERT_GT(alpha, 0);
  ASSERT_GT(beta, 0);
  ASSERT_EQ(::kill(beta, SIGKILL), 0);
  const int status = rpc::test::wait_for(r.pid, 15.0);
  ASSERT_NE(status, -1) << "supervisor did not exit";
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const std::string out = r.output();
  EXPECT_NE(out.find("'beta' (pid " + std::to_string(beta) + ") was killed by signal 9"), std::string::npos) << out;
  EXPECT_NE(out.find("stopped alpha"), std::string::npos) << out;
  EXPECT_FALSE(alive(alpha));
}

TEST(Supervisor, InterruptStopsEverythingCleanlyInReverseOrder) {
  SupRun r = start_supervisor({"up", "two_heartbeats"}, 12);
  ASSERT_TRUE(wait_output(r, "all 2 processes running", 15.0)) << r.output();
  const pid_t alpha = pid_of(r.output(), "alpha");
  const pid_t beta = pid_of(r.output(), "beta");
  ::kill(r.pid, SIGINT);
  const int status = rpc::test::wait_for(r.pid, 15.0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  const std::string out = r.output();
  const auto pb = out.find("stopped beta");
  const auto pa = out.find("stopped alpha");
  ASSERT_NE(pb, std::string::npos) << out;
  ASSERT_NE(pa, std::string::npos) << out;
  EXPECT_LT(pb, pa) << "beta was started last and must be stopped first";
  EXPECT_TRUE(std::regex_search(out, std::regex("stopped beta +\\(exited with code 0\\)"))) << out;
  EXPECT_FALSE(alive(alpha));
  EXPECT_FALSE(alive(beta));
}

TEST(Supervisor, UnknownLaunchListsAvailableOnes) {
  SupRun r = start_supervisor({"up", "no_such_launch"}, 13);
  const int status = rpc::test::wait_for(r.pid, 10.0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  const std::string out = r.output();
  EXPECT_NE(out.find("unknown launch 'no_such_launch'"), std::string::npos) << out;
  EXPECT_NE(out.find("  two_heartbeats"), std::string::npos) << out;
}

TEST(Supervisor, MissingBinaryIsRefusedBeforeAnythingStarts) {
  SupRun r = start_supervisor({"up", "missing_binary"}, 14);
  const int status = rpc::test::wait_for(r.pid, 10.0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  const std::string out = r.output();
  EXPECT_NE(out.find("process 'ghost': binary 'no_such_binary_here' not found"), std::string::npos) << out;
  EXPECT_EQ(out.find("started"), std::string::npos) << "nothing may start: " << out;
}

TEST(Supervisor, BadLaunchFileNamesFileAndKey) {
  SupRun r = start_supervisor({"up", "bad_key"}, 15);
  const int status = rpc::test::wait_for(r.pid, 10.0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_NE(r.output().find("bad_key.yaml: processes[0].exce: unknown key"), std::string::npos) << r.output();
}

TEST(Supervisor, ScenarioExitCodeDecidesTheRun) {
  SupRun ok = start_supervisor({"up", "scenario_ok"}, 16);
  int status = rpc::test::wait_for(ok.pid, 20.0);
  ASSERT_TRUE(WIFEXITED(status)) << ok.output();
  EXPECT_EQ(WEXITSTATUS(status), 0) << ok.output();
  SupRun bad = start_supervisor({"up", "scenario_fails"}, 17);
  status = rpc::test::wait_for(bad.pid, 20.0);
  ASSERT_TRUE(WIFEXITED(status)) << bad.output();
  EXPECT_EQ(WEXITSTATUS(status), 1) << bad.output();
  EXPECT_NE(bad.output().find("scenario 'check' exited with code 4"), std::string::npos) << bad.output();
}

TEST(Supervisor, LogOptionRecordsEveryProcessStatus) {
  const std::string log = testing::TempDir() + "/supervisor_run_" + std::to_string(::getpid()) + ".lcm";
  SupRun r = start_supervisor({"up", "two_heartbeats", "--log", log, "--duration", "1.5"}, 18);
  const int status = rpc::test::wait_for(r.pid, 20.0);
  ASSERT_TRUE(WIFEXITED(status)) << r.output();
  EXPECT_EQ(WEXITSTATUS(status), 0) << r.output();
  lcm::LogFile file(log, "r");
  ASSERT_TRUE(file.good()) << r.output();
  std::set<std::string> names;
  while (const lcm::LogEvent* ev = file.readNextEvent()) {
    if (ev->channel != "PROCESS_STATUS") continue;
    rpc::process_status_t m{};
    ASSERT_EQ(m.decode(ev->data, 0, ev->datalen), ev->datalen);
    names.insert(m.name);
  }
  EXPECT_EQ(names.count("alpha"), 1u);
  EXPECT_EQ(names.count("beta"), 1u);
  std::remove(log.c_str());
}
