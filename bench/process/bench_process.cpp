// Process-layer benchmarks (docs/performance.md "Process layer"), on the real binaries through the
// real supervisor:
//
//   bench_process rtf [--runs N]
//     Lockstep real-time factor of two scenarios, each run multi-process (real LCM between the
//     processes) and in-process (`--in-process`, the same nodes over the in-memory bus), side by
//     side: the humanoid 4 x walk-forward (KF estimator, planner, IHWBC, MuJoCo) and the
//     quadruped balance with a push (KF, WBIC, MuJoCo). The RTF is the bridge's robot time over
//     wall time between its first and last running PROCESS_STATUS (start-up excluded); the limit
//     is 1 ms over the per-tick compute sum (bridge + estimator + controller p50), the speed of
//     the loop if moving messages cost nothing.
//
//   bench_process latency [--seconds S] [--launch NAME]
//     Real-time humanoid balance at 1 kHz (bench/process/launch/humanoid_balance_rt.yaml: servo
//     path on CPU 1 under SCHED_FIFO, from the launch file; --launch humanoid_balance_rt_spin: the
//     same with the servo CPU spinning between ticks), multi-process then in-process.
//     One lcm-logger records every channel; its receive stamps give SENSORS -> JOINT_COMMAND per
//     tick (matched by seq), the two hops inside (SENSORS -> STATE -> JOINT_COMMAND), and the
//     raw LCM hop SENSORS -> SENSORS_ECHO of lcm_echo (bytes echoed on the nodes' transport, no decode, SCHED_FIFO on CPU 0)
//     in the same run as the reference. The first 2 s are warm-up and left out.
//     Needs root for SCHED_FIFO (without it the numbers are those of the normal scheduler).
//
//   bench_process rate [--seconds S]
//     Real-time tick rate of the bridges on this host (the figure a test must not assert): the
//     arm on emulated CAN hardware (motor_emulator + hw_bridge --mode realtime + PD hold) and the
//     humanoid in MuJoCo in real time (bench/process/launch/humanoid_balance_rt.yaml), each for
//     S wall seconds: ticks per second, deadline misses, bridge tick p50 / p99.
//
//   bench_process hogs [--seconds S]
//     The real-time humanoid balance (multi-process, SCHED_FIFO servo path on CPU 1) for S wall
//     seconds (default 60), first on the quiet host, then with two CPU hogs (busy loops at the
//     normal priority, one per core): SENSORS -> JOINT_COMMAND latency p50 / p99 / max from the
//     logger's stamps, ticks lost in the log, and each process's deadline misses, side by side.
//     Reported, never asserted (issue 14).
//
//   bench_process all    (rtf, latency, rate)
#include <lcm/lcm-cpp.hpp>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "../../tests/runtime/test_helpers.hpp"
#include "rpc/config/config.hpp"
#include "rpc/runtime/clock.hpp"

namespace {

const std::string kRoot = RPC_SOURCE_DIR;
const std::string kBin = std::string(RPC_BINARY_DIR) + "/bin/";
const std::string kBench = std::string(RPC_BINARY_DIR) + "/bench/";

std::string load_line() {
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  f >> a >> b >> c;
  return a + " " + b + " " + c;
}

struct Summary {
  bool ok = false;
  double wall_total_s = 0.0;
  std::map<std::string, std::map<std::string, double>> procs;  // name -> key -> value
  double get(const std::string& p, const std::string& k) const {
    auto it = procs.find(p);
    if (it == procs.end()) return 0.0;
    auto jt = it->second.find(k);
    return jt == it->second.end() ? 0.0 : jt->second;
  }
};

// One supervisor run of a launch; the summary it writes (--summary) read back.
Summary run_launch(const std::string& launch_dir, const std::string& launch, bool in_process,
                   const std::vector<std::string>& extra, int salt) {
  const std::string summary = "/tmp/bench_process_" + std::to_string(::getpid()) + ".yaml";
  std::vector<std::string> argv{kBin + "rpc_supervisor", "up", launch, "--launch-dir", kRoot + "/" + launch_dir,
                                "--lcm", rpc::test::unique_udpm_url(salt), "--summary", summary};
  if (in_process) argv.emplace_back("--in-process");
  argv.insert(argv.end(), extra.begin(), extra.end());
  Summary s;
  const int64_t t0 = rpc::runtime::mono_us();
  const pid_t pid = rpc::test::spawn(argv);
  const int st = rpc::test::wait_for(pid, 900.0);
  s.wall_total_s = static_cast<double>(rpc::runtime::mono_us() - t0) * 1e-6;
  if (st == -1) rpc::test::kill_and_reap(pid);
  s.ok = st != -1 && WIFEXITED(st) && WEXITSTATUS(st) == 0;
  try {
    const auto c = rpc::config::Config::load(summary);
    for (const auto& p : c.list("processes")) {
      auto& m = s.procs[p.get<std::string>("name")];
      for (const char* k : {"ticks", "robot_s", "wall_s", "rtf", "compute_p50_us", "compute_p99_us", "tick_rate_hz",
                            "deadline_misses"})
        m[k] = p.get<double>(k);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_process: %s\n", e.what());
    s.ok = false;
  }
  std::remove(summary.c_str());
  return s;
}

int bench_rtf(int runs) {
  struct Scenario {
    const char* title;
    const char* dir;
    const char* launch;
  };
  const Scenario scenarios[] = {
      {"humanoid 4 x walk-forward (KF, planner, IHWBC, MuJoCo)", "tests/walking/launch", "walk_forward_mujoco_kf"},
      {"quadruped balance + push (KF, WBIC, MuJoCo)", "bench/process/launch", "quadruped_balance_kf"},
  };
  std::printf("load before: %s\n\n", load_line().c_str());
  std::printf("| scenario | mode | robot s | wall s | RTF | wall incl. start-up s | tick compute p50 us "
              "(bridge + estimator + controller) | limit 1 ms / sum |\n|---|---|---|---|---|---|---|---|\n");
  int failures = 0;
  int salt = 1;
  for (const auto& sc : scenarios) {
    for (int r = 0; r < runs; ++r) {
      for (bool in_process : {false, true}) {
        const Summary s = run_launch(sc.dir, sc.launch, in_process, {}, salt++);
        const double b = s.get("sim_bridge", "compute_p50_us"), e = s.get("estimator", "compute_p50_us"),
                     c = s.get("controller", "compute_p50_us");
        const double sum = b + e + c;
        std::printf("| %s | %s | %.2f | %.2f | **%.2f×** | %.2f | %.0f (%.0f + %.0f + %.0f) | %.1f× |%s\n", sc.title,
                    in_process ? "in-process" : "multi-process", s.get("sim_bridge", "robot_s"),
                    s.get("sim_bridge", "wall_s"), s.get("sim_bridge", "rtf"), s.wall_total_s, sum, b, e, c,
                    sum > 0 ? 1000.0 / sum : 0.0, s.ok ? "" : " **scenario failed**");
        std::fflush(stdout);
        failures += !s.ok;
      }
    }
  }
  std::printf("\nload after: %s\n", load_line().c_str());
  return failures == 0 ? 0 : 1;
}

// ---- latency ---------------------------------------------------------------------------------

int64_t be64(const uint8_t* p) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | p[i];
  return static_cast<int64_t>(v);
}

struct Percentiles {
  std::size_t n = 0;
  double p50 = 0, p90 = 0, p99 = 0, max = 0;
};

Percentiles percentiles(std::vector<double> v) {
  Percentiles p;
  p.n = v.size();
  if (v.empty()) return p;
  std::sort(v.begin(), v.end());
  auto at = [&](double q) { return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))]; };
  p.p50 = at(0.5);
  p.p90 = at(0.9);
  p.p99 = at(0.99);
  p.max = v.back();
  return p;
}

// First receive stamp of every seq on each channel (utime and seq follow the fingerprint in
// SENSORS, STATE and JOINT_COMMAND; SENSORS_ECHO is SENSORS).
struct Stamps {
  std::map<std::string, std::map<int64_t, int64_t>> by_channel;  // channel -> seq -> logger stamp
  std::map<int64_t, int64_t> utime_of_seq;
};

Stamps read_log(const std::string& path) {
  Stamps s;
  lcm::LogFile f(path, "r");
  if (!f.good()) return s;
  while (const lcm::LogEvent* ev = f.readNextEvent()) {
    if (ev->channel != "SENSORS" && ev->channel != "STATE" && ev->channel != "JOINT_COMMAND" &&
        ev->channel != "SENSORS_ECHO")
      continue;
    if (ev->datalen < 24) continue;
    const auto* d = static_cast<const uint8_t*>(ev->data);
    const int64_t utime = be64(d + 8), seq = be64(d + 16);
    s.by_channel[ev->channel].emplace(seq, ev->timestamp);
    if (ev->channel == "SENSORS") s.utime_of_seq.emplace(seq, utime);
  }
  return s;
}

std::vector<double> hop(const Stamps& s, const std::string& from, const std::string& to, int64_t min_utime,
                        std::size_t* missing) {
  std::vector<double> out;
  *missing = 0;
  static const std::map<int64_t, int64_t> kNone;
  auto f = s.by_channel.find(from), t = s.by_channel.find(to);
  if (f == s.by_channel.end()) return out;
  const auto& answers = t == s.by_channel.end() ? kNone : t->second;
  for (const auto& [seq, stamp] : f->second) {
    auto u = s.utime_of_seq.find(seq);
    if (u == s.utime_of_seq.end() || u->second < min_utime) continue;
    const auto it = answers.find(seq);
    if (it == answers.end()) {
      ++*missing;
      continue;
    }
    out.push_back(static_cast<double>(it->second - stamp));
  }
  return out;
}

int bench_latency(double seconds, const std::string& launch) {
  std::printf("launch %s, load before: %s\n\n", launch.c_str(), load_line().c_str());
  std::printf("| mode | hop (logger stamps) | samples | missing | p50 us | p90 us | p99 us | max us |\n"
              "|---|---|---|---|---|---|---|---|\n");
  int salt = 40;
  int failures = 0;
  for (bool in_process : {false, true}) {
    const std::string url = rpc::test::unique_udpm_url(salt++);
    const std::string log = "/tmp/bench_process_latency_" + std::to_string(::getpid()) + ".lcm";
    const pid_t echo = rpc::test::spawn({kBench + "lcm_echo", "--lcm", url, "--rt-priority", "85", "--cpus", "0"});
    usleep(200000);
    char dur[32];
    std::snprintf(dur, sizeof(dur), "%.1f", seconds);
    std::vector<std::string> argv{kBin + "rpc_supervisor", "up", launch, "--launch-dir",
                                  kRoot + "/bench/process/launch", "--lcm", url, "--log", log, "--duration", dur};
    if (in_process) argv.emplace_back("--in-process");
    const pid_t sup = rpc::test::spawn(argv);
    const int st = rpc::test::wait_for(sup, seconds + 60.0);
    if (st == -1) rpc::test::kill_and_reap(sup);
    ::kill(echo, SIGTERM);
    rpc::test::wait_for(echo, 5.0);
    const Stamps s = read_log(log);
    std::remove(log.c_str());
    const char* mode = in_process ? "in-process (mirrored)" : "multi-process";
    const int64_t warm = 2000000;
    const std::pair<const char*, const char*> hops[] = {
        {"SENSORS", "JOINT_COMMAND"}, {"SENSORS", "STATE"}, {"STATE", "JOINT_COMMAND"}, {"SENSORS", "SENSORS_ECHO"}};
    for (const auto& [from, to] : hops) {
      std::size_t missing = 0;
      const Percentiles p = percentiles(hop(s, from, to, warm, &missing));
      std::printf("| %s | %s → %s | %zu | %zu | %.0f | %.0f | %.0f | %.0f |\n", mode, from, to, p.n, missing, p.p50,
                  p.p90, p.p99, p.max);
      failures += p.n == 0;
    }
    std::fflush(stdout);
  }
  std::printf("\nload after: %s\n", load_line().c_str());
  return failures == 0 ? 0 : 1;
}

int bench_rate(double seconds) {
  std::printf("load before: %s\n\n", load_line().c_str());
  std::printf("| launch | bridge | wall s | ticks/s | deadline misses | bridge tick p50 us | p99 us |\n"
              "|---|---|---|---|---|---|---|\n");
  char dur[32];
  std::snprintf(dur, sizeof(dur), "%.1f", seconds);
  struct Run {
    const char* dir;
    const char* launch;
    const char* bridge;
  };
  int failures = 0, salt = 60;
  for (const Run& r : {Run{"config/launch", "arm_hw_emulated", "hw_bridge"},
                       Run{"bench/process/launch", "humanoid_balance_rt", "sim_bridge"}}) {
    const Summary s = run_launch(r.dir, r.launch, false, {"--duration", dur}, salt++);
    std::printf("| %s | %s | %.2f | %.1f | %.0f | %.1f | %.1f |%s\n", r.launch, r.bridge, s.get(r.bridge, "wall_s"),
                s.get(r.bridge, "tick_rate_hz"), s.get(r.bridge, "deadline_misses"), s.get(r.bridge, "compute_p50_us"),
                s.get(r.bridge, "compute_p99_us"), s.ok ? "" : " **run failed**");
    std::fflush(stdout);
    failures += !s.ok;
  }
  std::printf("\nload after: %s\n", load_line().c_str());
  return failures == 0 ? 0 : 1;
}

int bench_hogs(double seconds) {
  std::printf("load before: %s\n\n", load_line().c_str());
  std::printf("| host | wall s | SENSORS → JOINT_COMMAND p50 us | p99 us | max us | ticks without a command in the log | "
              "deadline misses bridge / estimator / controller | bridge ticks/s | bridge tick p99 us |\n"
              "|---|---|---|---|---|---|---|---|---|\n");
  char dur[32];
  std::snprintf(dur, sizeof(dur), "%.1f", seconds);
  int failures = 0, salt = 80;
  for (int hogs : {0, 2}) {
    std::vector<pid_t> hog;
    for (int i = 0; i < hogs; ++i) hog.push_back(rpc::test::spawn({"/bin/sh", "-c", "while :; do :; done"}));
    const std::string log = "/tmp/bench_process_hogs_" + std::to_string(::getpid()) + ".lcm";
    const Summary s = run_launch("bench/process/launch", "humanoid_balance_rt", false,
                                 {"--duration", dur, "--log", log}, salt++);
    for (pid_t h : hog) rpc::test::kill_and_reap(h);
    const Stamps st = read_log(log);
    std::remove(log.c_str());
    std::size_t missing = 0;
    const Percentiles p = percentiles(hop(st, "SENSORS", "JOINT_COMMAND", 2000000, &missing));
    std::printf("| %s | %.1f | %.0f | %.0f | %.0f | %zu of %zu | %.0f / %.0f / %.0f | %.1f | %.0f |%s\n",
                hogs == 0 ? "quiet" : "2 CPU hogs", s.get("sim_bridge", "wall_s"), p.p50, p.p99, p.max, missing,
                p.n + missing, s.get("sim_bridge", "deadline_misses"), s.get("estimator", "deadline_misses"),
                s.get("controller", "deadline_misses"), s.get("sim_bridge", "tick_rate_hz"),
                s.get("sim_bridge", "compute_p99_us"), s.ok ? "" : " **run failed**");
    std::fflush(stdout);
    failures += !s.ok || p.n == 0;
  }
  std::printf("\nload after: %s\n", load_line().c_str());
  return failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string what = argc >= 2 ? argv[1] : "all";
  int runs = 1;
  double seconds = 12.0;
  std::string launch = "humanoid_balance_rt";
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--runs") runs = std::atoi(argv[i + 1]);
    if (k == "--seconds") seconds = std::atof(argv[i + 1]);
    if (k == "--launch") launch = argv[i + 1];
  }
  if (::chdir(kRoot.c_str()) != 0) return 2;
  int code = 0;
  if (what == "rtf" || what == "all") code |= bench_rtf(runs);
  if (what == "latency" || what == "all") code |= bench_latency(seconds, launch);
  if (what == "rate" || what == "all") code |= bench_rate(std::min(seconds, 6.0));
  if (what == "hogs") code |= bench_hogs(argc >= 4 ? seconds : 60.0);
  if (what != "rtf" && what != "latency" && what != "rate" && what != "all" && what != "hogs") {
    std::fprintf(stderr, "usage: bench_process [rtf|latency|rate|hogs|all] [--runs N] [--seconds S] [--launch NAME]\n");
    return 2;
  }
  return code;
}
