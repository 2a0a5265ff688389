// Convex MPC update time: quadruped trot (point feet) and humanoid walk (6-D wrenches with
// CoP and yaw-friction limits), N = 10, fixed inertia and VI-MPC.
//
// The problems are recorded from closed-loop runs of LocomotionMpc with the simulated single
// rigid body of tests/mpc (srbd_sim.hpp), so the schedule, the contact points, the state and
// hence the active sets move as on the robot; replaying them in order keeps the warm start
// realistic (one call per MPC step, the previous active set shifted by one step).
//   quadruped: trot (period 0.3 s), dt 0.03 s, 10 s: ramp to 0.5 m/s, 0.5 m/s straight, then
//              turning at 0.5 rad/s, then with 0.2 m/s sideways;
//   humanoid:  alternating single (0.3 s) / double (0.1 s) support, dt 0.05 s, 0.3 m/s and
//              0.6 rad/s while the arms swing out and back (the VI-MPC manoeuvre).
// main() first prints a table from a manual loop: per-call wall and thread-CPU p50 / p99 of
// the full update (build + solve), of build() and of solve() separately, with the QP sizes;
// `--callgrind` instead replays every sequence once (for valgrind --tool=callgrind, see
// docs/performance.md) and `--no_table` skips the table. Then the Google Benchmark cases.
#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "mpc_fixtures.hpp"
#include "rpc/mpc/convex_mpc.hpp"
#include "rpc/mpc/inertia_predictor.hpp"
#include "rpc/mpc/locomotion_mpc.hpp"
#include "rpc/qp/qp_solver.hpp"
#include "srbd_sim.hpp"

namespace {

using namespace rpc::mpc;

// A recorded closed loop: the LocomotionMpc inputs and the MpcProblems it built.
struct Recording {
  LocomotionMpcConfig cfg;
  std::unique_ptr<GaitTable> gait;
  std::vector<LocomotionInput> inputs;       // what LocomotionMpc saw (quadruped)
  std::vector<Eigen::MatrixXd> joint_plans;  // VI-MPC predicted joints per tick (humanoid)
  std::vector<MpcProblem> problems;          // fixed inertia
  std::vector<MpcProblem> vi_problems;       // VI-MPC (humanoid)
  test::RobotFixture robot;
  std::unique_ptr<InertiaPredictor> predictor;
};

// Nominal: mu 0.6, 0.5 m/s (then turning / sideways). Stressed: mu 0.3 and 1 m/s with a
// 1 rad/s turn, so that friction rows are active and the warm start has work to do.
Recording record_quadruped(bool stressed) {
  Recording r;
  r.robot = test::quadruped();
  r.cfg = test::quadruped_locomotion_config(r.robot);
  if (stressed) {
    for (ContactSpec& c : r.cfg.mpc.contacts) c.mu = 0.3;
  }
  r.gait = std::make_unique<GaitTable>(GaitTable::trot(0.3));
  SwingConfig swing;
  swing.apex_height = 0.06;
  test::StandingRig rig(r.robot, r.cfg, *r.gait, swing);
  const auto command = [stressed](double t) {
    const double s = std::min(1.0, t);
    VelocityCommand c{0.5 * s, 0.0, 0.0};
    if (t > 4.0 && t < 7.0) c.yaw_rate = 0.5;
    if (t >= 7.0) c.vy = 0.2;
    if (stressed) c = VelocityCommand{1.0 * s, 0.0, t > 4.0 ? 1.0 : 0.0};
    return c;
  };
  test::ClosedLoop loop{rig.plant, rig.feet, rig.loco, command};
  loop.on_mpc = [&](const LocomotionInput& in) {
    if (in.time < 1.0) return;  // skip the start-up ramp
    r.inputs.push_back(in);
    r.problems.push_back(rig.loco.problem());
  };
  loop.run(0.0, 10.0, nullptr);
  return r;
}

Recording record_humanoid() {
  Recording r;
  r.robot = test::humanoid();
  r.cfg = test::humanoid_locomotion_config(r.robot);
  r.gait = std::make_unique<GaitTable>(GaitTable::biped_walk(0.3, 0.1));
  r.predictor = std::make_unique<InertiaPredictor>(r.robot.rs->model());
  const test::ArmSwing arms(r.robot);
  InertiaPredictor body(r.robot.rs->model());
  SwingConfig swing;
  swing.apex_height = 0.05;
  test::StandingRig rig(r.robot, r.cfg, *r.gait, swing, [&](double t) {
    return Eigen::Matrix3d(body.compute(Eigen::Vector3d::Zero(), arms.joints(t)));
  });
  rig.loco.use_inertia_predictor(r.predictor.get());
  Eigen::MatrixXd plan(arms.nj, r.cfg.mpc.horizon + 1);
  test::ClosedLoop loop{rig.plant, rig.feet, rig.loco,
                        [](double t) {
                          const double s = std::min(1.0, t / 0.5);
                          return VelocityCommand{0.3 * s, 0.0, 0.6 * s};
                        },
                        [&](double t) -> const Eigen::MatrixXd* {
                          arms.plan(t, r.cfg.mpc.dt, plan);
                          return &plan;
                        }};
  loop.on_mpc = [&](const LocomotionInput& in) {
    if (in.time < 1.0) return;
    r.vi_problems.push_back(rig.loco.problem());
    MpcProblem fixed = rig.loco.problem();
    fill_fixed_inertia(r.cfg.mpc.body_inertia, fixed);
    r.problems.push_back(fixed);
    r.joint_plans.push_back(plan);
  };
  loop.run(0.0, 10.0, nullptr);
  return r;
}

const Recording& quadruped() {
  static const Recording r = record_quadruped(false);
  return r;
}
const Recording& quadruped_stressed() {
  static const Recording r = record_quadruped(true);
  return r;
}
const Recording& humanoid() {
  static const Recording r = record_humanoid();
  return r;
}

// Replays the problems in order; the time stamps of every new pass are shifted by the
// recording's length so that the warm start keeps shifting forwards.
class Replay {
 public:
  Replay(const std::vector<MpcProblem>& problems, double dt)
      : problems_(problems), dt_(dt), current_(problems.front()) {}
  const MpcProblem& next() {
    const MpcProblem& src = problems_[i_];
    current_ = src;  // same sizes: no allocation
    current_.time = src.time + pass_ * (problems_.size() + 1) * dt_;
    if (++i_ == problems_.size()) {
      i_ = 0;
      ++pass_;
    }
    return current_;
  }
  std::size_t size() const { return problems_.size(); }

 private:
  const std::vector<MpcProblem>& problems_;
  double dt_;
  MpcProblem current_;
  std::size_t i_ = 0;
  int pass_ = 0;
};

double thread_cpu_us() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e6 * static_cast<double>(ts.tv_sec) + 1e-3 * static_cast<double>(ts.tv_nsec);
}
double wall_us() {
  return std::chrono::duration<double, std::micro>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

struct Percentiles {
  std::vector<double> v;
  double at(double q) {
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
  }
};

void table_row(const char* name, const std::vector<MpcProblem>& problems, const MpcConfig& cfg,
               int calls) {
  ConvexMpc mpc(cfg);
  Replay replay(problems, cfg.dt);
  for (std::size_t i = 0; i < replay.size(); ++i) mpc.update(replay.next());  // warm-up pass
  Percentiles full_wall, full_cpu, build_cpu, solve_cpu;
  double n_sum = 0, m_sum = 0, active_sum = 0, iters = 0, changes = 0;
  int failed = 0;
  for (int i = 0; i < calls; ++i) {
    const MpcProblem& p = replay.next();
    const double w0 = wall_us(), c0 = thread_cpu_us();
    mpc.build(p);
    const double c1 = thread_cpu_us();
    const MpcSolution& s = mpc.solve();
    const double c2 = thread_cpu_us(), w2 = wall_us();
    full_wall.v.push_back(w2 - w0);
    full_cpu.v.push_back(c2 - c0);
    build_cpu.v.push_back(c1 - c0);
    solve_cpu.v.push_back(c2 - c1);
    failed += s.ok() ? 0 : 1;
    n_sum += s.num_variables;
    m_sum += s.num_rows;
    active_sum += s.num_active;
    iters += s.iterations;
    changes += s.active_set_changes;
  }
  std::printf(
      "| %s | %d | %.0f / %.0f / %.1f | %.2f / %.2f | %d | %.1f | %.1f | %.1f | %.1f | %.1f | "
      "%.1f | %.1f |\n",
      name, calls, n_sum / calls, m_sum / calls, active_sum / calls, iters / calls, changes / calls,
      failed, full_wall.at(0.5), full_wall.at(0.99), full_cpu.at(0.5), full_cpu.at(0.99),
      build_cpu.at(0.5), solve_cpu.at(0.5), solve_cpu.at(0.99));
}

void percentile_table() {
  const Recording& q = quadruped();
  const Recording& qs = quadruped_stressed();
  const Recording& h = humanoid();
  MpcConfig cold = q.cfg.mpc, cold_s = qs.cfg.mpc, cold_h = h.cfg.mpc;
  cold.warm_start = cold_s.warm_start = cold_h.warm_start = false;
  std::printf(
      "| problem | calls | n / rows / active (mean) | passes / changes (mean) | failed | wall p50 "
      "[us] | wall p99 [us] | CPU p50 [us] | CPU p99 [us] | build CPU p50 [us] | solve CPU "
      "p50 [us] | solve CPU p99 [us] "
      "|\n|---|---:|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  table_row("quadruped trot N=10 (warm)", q.problems, q.cfg.mpc, 20000);
  table_row("quadruped trot N=10 (cold)", q.problems, cold, 20000);
  table_row("quadruped trot N=10, mu 0.3, 1 m/s + 1 rad/s (warm)", qs.problems, qs.cfg.mpc, 20000);
  table_row("quadruped trot N=10, mu 0.3, 1 m/s + 1 rad/s (cold)", qs.problems, cold_s, 20000);
  table_row("humanoid walk N=10, wrench (fixed inertia)", h.problems, h.cfg.mpc, 10000);
  table_row("humanoid walk N=10, wrench (fixed inertia, cold)", h.problems, cold_h, 10000);
  table_row("humanoid walk N=10, wrench (VI-MPC inertias)", h.vi_problems, h.cfg.mpc, 10000);
  std::fflush(stdout);
}

// For valgrind --tool=callgrind --toggle-collect='*callgrind_replay*': every recorded
// problem of a sequence twice, warm-started in order (the recordings are made before, outside
// the collected function). Prints the number of calls to divide the counts by.
__attribute__((noinline)) void callgrind_replay(const std::vector<MpcProblem>& problems,
                                                const MpcConfig& cfg, const char* name) {
  ConvexMpc mpc(cfg);
  Replay replay(problems, cfg.dt);
  const std::size_t calls = 2 * replay.size();
  for (std::size_t i = 0; i < calls; ++i) mpc.update(replay.next());
  std::printf("%s: %zu ConvexMpc::update calls\n", name, calls);
}

__attribute__((noinline)) void callgrind_replay_vi(const Recording& h) {
  MpcProblem p = h.vi_problems.front();
  for (const Eigen::MatrixXd& plan : h.joint_plans) h.predictor->fill(plan, p);
  std::printf("humanoid: %zu InertiaPredictor::fill calls\n", h.joint_plans.size());
}

void callgrind_pass() {
  const std::string which =
      std::getenv("RPC_CALLGRIND_CASE") ? std::getenv("RPC_CALLGRIND_CASE") : "";
  if (which.empty() || which == "quadruped") {
    callgrind_replay(quadruped().problems, quadruped().cfg.mpc, "quadruped trot");
  }
  if (which.empty() || which == "stressed") {
    callgrind_replay(quadruped_stressed().problems, quadruped_stressed().cfg.mpc,
                     "quadruped trot, stressed");
  }
  if (which.empty() || which == "humanoid") {
    callgrind_replay(humanoid().problems, humanoid().cfg.mpc, "humanoid walk (fixed inertia)");
  }
  if (which.empty() || which == "vi") callgrind_replay_vi(humanoid());
}

void BM_QuadrupedTrotUpdate(benchmark::State& state) {
  const Recording& r = state.range(1) ? quadruped_stressed() : quadruped();
  MpcConfig cfg = r.cfg.mpc;
  cfg.warm_start = state.range(0) != 0;
  ConvexMpc mpc(cfg);
  Replay replay(r.problems, cfg.dt);
  for (auto _ : state) benchmark::DoNotOptimize(mpc.update(replay.next()).objective);
}

void BM_QuadrupedTrotBuild(benchmark::State& state) {
  const Recording& r = quadruped();
  ConvexMpc mpc(r.cfg.mpc);
  Replay replay(r.problems, r.cfg.mpc.dt);
  for (auto _ : state) benchmark::DoNotOptimize(mpc.build(replay.next()));
}

void BM_QuadrupedTrotCopyOnly(benchmark::State& state) {  // the replay's own cost
  const Recording& r = quadruped();
  Replay replay(r.problems, r.cfg.mpc.dt);
  for (auto _ : state) benchmark::DoNotOptimize(replay.next().time);
}

// The same condensed QPs solved by rpc::qp::QpSolver (dense null-space Goldfarb-Idnani,
// Hessian factorised in every solve, no warm start: what the MPC would cost with lib/qp).
struct DenseQp {
  Eigen::MatrixXd G, CE, CI;
  Eigen::VectorXd g, ce0, ci0;
  std::unique_ptr<rpc::qp::QpSolver> solver;
};

void BM_QuadrupedTrotSolveWithRpcQp(benchmark::State& state) {
  const Recording& r = quadruped();
  ConvexMpc mpc(r.cfg.mpc);
  Replay replay(r.problems, r.cfg.mpc.dt);
  std::vector<DenseQp> qps(replay.size());
  for (DenseQp& d : qps) {
    mpc.build(replay.next());
    const CondensedMpcQp& qp = mpc.qp();
    const int n = qp.num_variables(), m = qp.num_rows();
    d.G = qp.hessian().selfadjointView<Eigen::Lower>();
    d.g = qp.gradient();
    d.CE = Eigen::MatrixXd::Zero(0, n);
    d.ce0 = Eigen::VectorXd::Zero(0);
    d.CI = Eigen::MatrixXd::Zero(m, n);
    d.ci0 = Eigen::VectorXd::Zero(m);
    for (int j = 0; j < m; ++j) {
      d.CI.row(j).segment(qp.rows().offset(j), qp.rows().width(j)) =
          qp.rows().coeff.col(j).head(qp.rows().width(j)).transpose();
      d.ci0(j) = -qp.rows().lower(j);
    }
    d.solver = std::make_unique<rpc::qp::QpSolver>(n, 0, m);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    DenseQp& d = qps[i];
    benchmark::DoNotOptimize(d.solver->solve(d.G, d.g, d.CE, d.ce0, d.CI, d.ci0).objective);
    i = (i + 1) % qps.size();
  }
}

void BM_QuadrupedLocomotionTick(benchmark::State& state) {  // the whole planner tick
  const Recording& r = quadruped();
  LocomotionMpc loco(r.cfg, *r.gait);
  loco.reset(r.inputs.front().time);
  LocomotionInput in = r.inputs.front();
  const double length = r.inputs.back().time - r.inputs.front().time + r.cfg.mpc.dt;
  std::size_t i = 0;
  int pass = 0;
  for (auto _ : state) {
    in = r.inputs[i];
    in.time += pass * length;  // 9 s: a multiple of the gait period, no phase jump
    benchmark::DoNotOptimize(loco.update(in).objective);
    if (++i == r.inputs.size()) {
      i = 0;
      ++pass;
    }
  }
}

void BM_HumanoidWrenchUpdate(benchmark::State& state) {
  const Recording& r = humanoid();
  ConvexMpc mpc(r.cfg.mpc);
  Replay replay(state.range(0) ? r.vi_problems : r.problems, r.cfg.mpc.dt);
  for (auto _ : state) benchmark::DoNotOptimize(mpc.update(replay.next()).objective);
}

void BM_HumanoidViInertias(benchmark::State& state) {  // the VI-MPC extra: N + 1 inertias
  const Recording& r = humanoid();
  MpcProblem p = r.vi_problems.front();
  std::size_t i = 0;
  for (auto _ : state) {
    r.predictor->fill(r.joint_plans[i], p);
    benchmark::DoNotOptimize(p.inertia[3](0, 0));
    i = (i + 1) % r.joint_plans.size();
  }
}

void BM_HumanoidFixedInertias(benchmark::State& state) {  // the fixed-inertia equivalent
  const Recording& r = humanoid();
  MpcProblem p = r.problems.front();
  for (auto _ : state) {
    fill_fixed_inertia(r.cfg.mpc.body_inertia, p);
    benchmark::DoNotOptimize(p.inertia[3](0, 0));
  }
}

}  // namespace

// Args: warm start (1) or cold (0); nominal (0) or stressed (1) recording.
BENCHMARK(BM_QuadrupedTrotUpdate)
    ->Args({1, 0})
    ->Args({0, 0})
    ->Args({1, 1})
    ->Args({0, 1})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QuadrupedTrotBuild)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QuadrupedTrotCopyOnly)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QuadrupedTrotSolveWithRpcQp)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QuadrupedLocomotionTick)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HumanoidWrenchUpdate)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HumanoidViInertias)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HumanoidFixedInertias)->Unit(benchmark::kMicrosecond);

int main(int argc, char** argv) {
  bool table = true, callgrind = false;
  for (int i = 1; i < argc; ++i) {
    table = table && std::strcmp(argv[i], "--no_table") != 0;
    callgrind = callgrind || std::strcmp(argv[i], "--callgrind") == 0;
  }
  if (callgrind) {
    callgrind_pass();
    return 0;
  }
  benchmark::Initialize(&argc, argv);
  if (table) percentile_table();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
