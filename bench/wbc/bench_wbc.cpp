// Whole-body-control tick time: RobotSystem::update + TCIContainer::update_all +
// WBC solve, for humanoid IHWBC, humanoid WBIC and quadruped WBIC.
//
// main() first runs a manual loop of 10 000 ticks per configuration (after 200
// warm-up ticks) on a slowly varying state (sinusoidal joint motion and
// velocities, so the QP active set and the projections change like in a control
// loop) and prints p50 / p99 / max of the wall time and of the thread CPU time
// per tick. Then the Google Benchmark cases (whole tick and its parts) run.
#include <benchmark/benchmark.h>
#include <time.h>
#include <valgrind/callgrind.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <functional>
#include <memory>
#include <vector>

#include "rpc/wbc/ihwbc.hpp"
#include "rpc/wbc/wbic.hpp"
#include "wbc_fixtures.hpp"

namespace {

using rpc::wbc::TCIContainer;
namespace fx = rpc::wbc::test;

struct Rig {
  std::unique_ptr<rpc::model::RobotSystem> rs;
  TCIContainer tci;
  Eigen::VectorXd q0, q, v;
  std::unique_ptr<rpc::wbc::Ihwbc> ihwbc;
  std::unique_ptr<rpc::wbc::Wbic> wbic;
  long k = 0;

  // State at tick k: joints oscillate by 0.02 rad at ~1 Hz, velocities consistent.
  void advance() {
    const double t = 0.001 * static_cast<double>(k++);
    const int nfb = rs->model().floating_base() ? 6 : 0;
    for (int i = nfb; i < rs->nv(); ++i) {
      const double w = 6.0 + 0.1 * i;
      q(i + (nfb ? 1 : 0)) = q0(i + (nfb ? 1 : 0)) + 0.02 * std::sin(w * t);
      v(i) = 0.02 * w * std::cos(w * t);
    }
  }
  bool tick() {
    rs->update(q, v);
    tci.update_all(*rs, q, v);
    return ihwbc ? ihwbc->solve(*rs, tci, q, v) : wbic->solve(*rs, tci, q, v);
  }
};

std::unique_ptr<Rig> make_rig(const std::string& robot, bool use_ihwbc) {
  auto rig = std::make_unique<Rig>();
  rig->rs = fx::load_robot(robot, true);
  if (robot == "humanoid") {
    rig->q0 = fx::humanoid_standing_q(*rig->rs);
    fx::build_humanoid_tci(*rig->rs, rig->tci);
  } else {
    rig->q0 = fx::quadruped_standing_q(*rig->rs);
    fx::build_quadruped_tci(*rig->rs, rig->tci);
  }
  rig->q = rig->q0;
  rig->v = Eigen::VectorXd::Zero(rig->rs->nv());
  fx::hold_current(rig->tci, *rig->rs, rig->q, rig->v);
  if (use_ihwbc) {
    rig->ihwbc = std::make_unique<rpc::wbc::Ihwbc>(*rig->rs, rig->tci);
  } else {
    rig->wbic = std::make_unique<rpc::wbc::Wbic>(*rig->rs, rig->tci);
  }
  return rig;
}

double thread_cpu_us() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e6 * static_cast<double>(ts.tv_sec) + 1e-3 * static_cast<double>(ts.tv_nsec);
}

struct Configuration {
  const char* name;
  const char* robot;
  bool ihwbc;
};
constexpr Configuration kConfigurations[] = {{"humanoid IHWBC", "humanoid", true},
                                             {"humanoid WBIC", "humanoid", false},
                                             {"quadruped WBIC", "quadruped", false}};

void percentile_table() {
  std::printf(
      "| configuration | ticks | failed solves | wall p50 [us] | wall p99 [us] | wall max [us] | "
      "CPU p50 [us] | CPU p99 [us] | CPU max [us] |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const auto& c : kConfigurations) {
    auto rig = make_rig(c.robot, c.ihwbc);
    for (int i = 0; i < 200; ++i) {
      rig->advance();
      rig->tick();
    }
    const int N = 10000;
    std::vector<double> wall(N), cpu(N);
    int failed = 0;
    for (int i = 0; i < N; ++i) {
      rig->advance();
      const double c0 = thread_cpu_us();
      const auto t0 = std::chrono::steady_clock::now();
      failed += rig->tick() ? 0 : 1;
      const auto t1 = std::chrono::steady_clock::now();
      cpu[i] = thread_cpu_us() - c0;
      wall[i] = std::chrono::duration<double, std::micro>(t1 - t0).count();
    }
    std::sort(wall.begin(), wall.end());
    std::sort(cpu.begin(), cpu.end());
    std::printf("| %s | %d | %d | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f |\n", c.name, N, failed,
                wall[N / 2], wall[N * 99 / 100], wall[N - 1], cpu[N / 2], cpu[N * 99 / 100],
                cpu[N - 1]);
  }
  std::fflush(stdout);
}

void run_part(benchmark::State& state, const std::string& robot, bool ihwbc, int part) {
  auto rig = make_rig(robot, ihwbc);
  rig->advance();
  rig->tick();
  for (auto _ : state) {
    rig->advance();
    if (part == 0) {
      benchmark::DoNotOptimize(rig->tick());
    } else {
      rig->rs->update(rig->q, rig->v);
      if (part >= 2) rig->tci.update_all(*rig->rs, rig->q, rig->v);
    }
  }
}

void BM_HumanoidIhwbcTick(benchmark::State& s) { run_part(s, "humanoid", true, 0); }
void BM_HumanoidWbicTick(benchmark::State& s) { run_part(s, "humanoid", false, 0); }
void BM_QuadrupedWbicTick(benchmark::State& s) { run_part(s, "quadruped", false, 0); }
void BM_HumanoidRobotUpdate(benchmark::State& s) { run_part(s, "humanoid", true, 1); }
void BM_HumanoidRobotAndTciUpdate(benchmark::State& s) { run_part(s, "humanoid", true, 2); }
void BM_QuadrupedRobotAndTciUpdate(benchmark::State& s) { run_part(s, "quadruped", false, 2); }

}  // namespace

BENCHMARK(BM_HumanoidIhwbcTick)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HumanoidWbicTick)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QuadrupedWbicTick)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HumanoidRobotUpdate)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HumanoidRobotAndTciUpdate)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QuadrupedRobotAndTciUpdate)->Unit(benchmark::kMicrosecond);

/// --instructions=N: under `valgrind --tool=callgrind --collect-atstart=no`,
/// N ticks (and N robot + TCI updates) per configuration with collection on,
/// dumped per case (bench/callgrind_counts.sh BUILD N bench_wbc makes the table).
void count_instructions(int n) {
  for (const auto& c : kConfigurations) {
    auto rig = make_rig(c.robot, c.ihwbc);
    for (int i = 0; i < 200; ++i) {
      rig->advance();
      rig->tick();
    }
    const std::string tick_name = std::string(c.name) + " tick";
    CALLGRIND_TOGGLE_COLLECT;
    for (int i = 0; i < n; ++i) {
      rig->advance();
      rig->tick();
    }
    CALLGRIND_TOGGLE_COLLECT;
    CALLGRIND_DUMP_STATS_AT(tick_name.c_str());
    CALLGRIND_TOGGLE_COLLECT;
    for (int i = 0; i < n; ++i) {
      rig->advance();
      rig->rs->update(rig->q, rig->v);
      rig->tci.update_all(*rig->rs, rig->q, rig->v);
    }
    CALLGRIND_TOGGLE_COLLECT;
    const std::string update_name = std::string(c.robot) + " RobotSystem+TCI update";
    CALLGRIND_DUMP_STATS_AT(update_name.c_str());
  }
}

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--instructions=", 0) == 0) {
      count_instructions(std::atoi(a.c_str() + 15));
      return 0;
    }
  }
  bool table = true;  // --no_table: only the Google Benchmark cases (e.g. for profiling)
  for (int i = 1; i < argc; ++i) table = table && std::string(argv[i]) != "--no_table";
  benchmark::Initialize(&argc, argv);
  if (table) percentile_table();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
