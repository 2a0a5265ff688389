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

// Alive and not a zombie (an orphan's zombie waits for whoever adopted it to reap it).
bool running(pid_t pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/stat");
  std::string stat;
  if (!std::getline(f, stat)) return false;
  const auto close = stat.rfind(')');
  return close != std::string::npos && close + 2 < stat.size() && stat[close + 2] != 'Z';
}

pid_t restarted_pid(const std::string& out, const std::string& name, int nth) {
  const std::regex re("restarted " + name + " +pid ([0-9]+)");
  int k = 0;
  for (auto it = std::sregex_iterator(out.begin(), out.end(), re); it != std::sregex_iterator(); ++it) {
    if (++k == nth) return static_cast<pid_t>(std::stoi((*it)[1]));
  }
  return -1;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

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

// `wait: spin` takes a whole CPU: refused without a pinned CPU, and when another process pinned
// to that CPU would not preempt the spinner (it would starve), naming the file and the key.
TEST(Supervisor, SpinWithoutPinnedCpuOrOverAnotherProcessIsRefused) {
  SupRun r = start_supervisor({"up", "spin_no_cpus"}, 30);
  int status = rpc::test::wait_for(r.pid, 10.0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_NE(r.output().find("spin_no_cpus.yaml: processes[0].realtime.wait: spin needs cpus"), std::string::npos)
      << r.output();
  EXPECT_EQ(r.output().find("started"), std::string::npos) << "nothing may start: " << r.output();
  SupRun s = start_supervisor({"up", "spin_starves"}, 31);
  status = rpc::test::wait_for(s.pid, 10.0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_NE(s.output().find("spin_starves.yaml: processes[0].realtime.wait: spin on cpus 1 would starve 'beta'"),
            std::string::npos)
      << s.output();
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

// A hung process (SIGSTOP: alive, silent) is named by the supervisor, which goes on (policy
// report) and says so again when it responds. The detection time is printed (liveness 0.15 s).
TEST(Supervisor, HungProcessIsNamedAndReported) {
  SupRun r = start_supervisor({"up", "hang_report"}, 21);
  ASSERT_TRUE(wait_output(r, "all 2 processes running", 15.0)) << r.output();
  const pid_t beat = pid_of(r.output(), "beat");
  ASSERT_GT(beat, 0);
  usleep(300000);
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(::kill(beat, SIGSTOP), 0);
  ASSERT_TRUE(wait_output(r, "'beat' (pid " + std::to_string(beat) + ") is hung", 10.0)) << r.output();
  std::printf("[supervisor] SIGSTOP -> named hung after %.0f ms (liveness timeout 150 ms)\n", 1e3 * seconds_since(t0));
  EXPECT_NE(r.output().find("reporting only"), std::string::npos);
  ::kill(beat, SIGCONT);
  EXPECT_TRUE(wait_output(r, "'beat' (pid " + std::to_string(beat) + ") responds again", 10.0)) << r.output();
  EXPECT_TRUE(alive(r.pid)) << "report: the launch goes on";
  ::kill(r.pid, SIGINT);
  const int status = rpc::test::wait_for(r.pid, 15.0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

// on_hang: restart -> the hung process is killed and the restart policy brings it back.
TEST(Supervisor, HungProcessIsKilledAndRestarted) {
  SupRun r = start_supervisor({"up", "hang_restart"}, 22);
  ASSERT_TRUE(wait_output(r, "all 2 processes running", 15.0)) << r.output();
  const pid_t beat = pid_of(r.output(), "beat"), alpha = pid_of(r.output(), "alpha");
  usleep(300000);
  ASSERT_EQ(::kill(beat, SIGSTOP), 0);
  ASSERT_TRUE(wait_output(r, "restarted beat", 10.0)) << r.output();
  const std::string out = r.output();
  EXPECT_NE(out.find("'beat' (pid " + std::to_string(beat) + ") was killed as hung; restart 1/3"), std::string::npos)
      << out;
  const pid_t again = restarted_pid(out, "beat", 1);
  ASSERT_GT(again, 0);
  EXPECT_NE(again, beat);
  usleep(500000);
  EXPECT_TRUE(running(again)) << "the restarted process runs";
  EXPECT_FALSE(running(beat)) << "the hung one is gone";
  EXPECT_TRUE(running(alpha)) << "the others were left alone";
  EXPECT_EQ(r.output().find("is hung", out.find("restarted beat")), std::string::npos)
      << "the restarted process is not taken for hung while it starts";
  ::kill(r.pid, SIGINT);
  EXPECT_NE(rpc::test::wait_for(r.pid, 15.0), -1);
}

// restart: on-failure, max 2 -> two crashes are survived, the third stops the launch (exit 1).
TEST(Supervisor, CrashedProcessIsRestartedUpToItsLimit) {
  SupRun r = start_supervisor({"up", "restart_crash"}, 23);
  ASSERT_TRUE(wait_output(r, "all 2 processes running", 15.0)) << r.output();
  pid_t beat = pid_of(r.output(), "beat");
  const pid_t alpha = pid_of(r.output(), "alpha");
  for (int k = 1; k <= 2; ++k) {
    ASSERT_EQ(::kill(beat, SIGKILL), 0);
    ASSERT_TRUE(wait_output(r, "restart " + std::to_string(k) + "/2", 10.0)) << r.output();
    const auto t0 = std::chrono::steady_clock::now();
    pid_t next = -1;
    while ((next = restarted_pid(r.output(), "beat", k)) < 0 && seconds_since(t0) < 10.0) usleep(20000);
    ASSERT_GT(next, 0) << r.output();
    beat = next;
    usleep(200000);
    EXPECT_TRUE(running(alpha));
  }
  ASSERT_EQ(::kill(beat, SIGKILL), 0);
  const int status = rpc::test::wait_for(r.pid, 15.0);
  ASSERT_NE(status, -1);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1) << r.output();
  EXPECT_NE(r.output().find("after 2 restarts (max)"), std::string::npos) << r.output();
  EXPECT_FALSE(running(alpha));
}

// kill -9 of the supervisor: its children get SIGTERM (PR_SET_PDEATHSIG) and stop on their own.
TEST(Supervisor, ChildrenNeverOutliveTheSupervisor) {
  SupRun r = start_supervisor({"up", "two_heartbeats"}, 24);
  ASSERT_TRUE(wait_output(r, "all 2 processes running", 15.0)) << r.output();
  const pid_t alpha = pid_of(r.output(), "alpha"), beta = pid_of(r.output(), "beta");
  ASSERT_TRUE(running(alpha) && running(beta));
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(::kill(r.pid, SIGKILL), 0);
  rpc::test::wait_for(r.pid, 5.0);
  while ((running(alpha) || running(beta)) && seconds_since(t0) < 10.0) usleep(5000);
  std::printf("[supervisor] kill -9 of the supervisor -> children gone after %.0f ms\n", 1e3 * seconds_since(t0));
  EXPECT_FALSE(running(alpha));
  EXPECT_FALSE(running(beta));
}
