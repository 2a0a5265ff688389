// QP solve time at whole-body-control and MPC sizes: cold, Hessian reuse, warm start.
//
// Each benchmark cycles through a sequence of 64 nearby problems (same G, CE, CI; g0 and
// ci0 drifting ~1% per tick as in a control loop), so warm start sees realistic changes.
//   cold:    solve(G, g0, CE, ce0, CI, ci0)       (Cholesky + L^{-T} every solve)
//   reuse_G: set_hessian(G) once, solve(g0, ...)  (empty initial active set)
//   warm:    reuse_G + previous active set as guess
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "rpc/qp/qp_solver.hpp"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

MatrixXd randn(std::mt19937& rng, int r, int c) {
  std::normal_distribution<double> nd(0.0, 1.0);
  MatrixXd m(r, c);
  for (int j = 0; j < c; ++j)
    for (int i = 0; i < r; ++i) m(i, j) = nd(rng);
  return m;
}

struct Sequence {
  MatrixXd G, CE, CI;
  VectorXd ce0;
  std::vector<VectorXd> g0, ci0;
};

Sequence make_sequence(int n, int m_eq, int m_in, unsigned seed) {
  std::mt19937 rng(seed);
  Sequence s;
  const MatrixXd M = randn(rng, n, n);
  s.G = M.transpose() * M / n + 0.1 * MatrixXd::Identity(n, n);
  const VectorXd xf = randn(rng, n, 1);
  s.CE = randn(rng, m_eq, n);
  s.ce0 = -s.CE * xf;
  s.CI = randn(rng, m_in, n);
  std::uniform_real_distribution<double> ud(0.0, 1.0);
  VectorXd g0 = 10.0 * randn(rng, n, 1);
  VectorXd ci0 = -s.CI * xf;
  for (int i = 0; i < m_in; ++i) ci0(i) += ud(rng) < 0.33 ? 0.0 : ud(rng);
  for (int k = 0; k < 64; ++k) {
    g0 += 0.1 * randn(rng, n, 1);
    ci0 += 0.002 * randn(rng, m_in, 1).cwiseAbs();
    s.g0.push_back(g0);
    s.ci0.push_back(ci0);
  }
  return s;
}

enum Mode { kCold = 0, kReuseG = 1, kWarm = 2 };

void BM_Qp(benchmark::State& state) {
  const int n = int(state.range(0)), m_eq = int(state.range(1)), m_in = int(state.range(2));
  const Mode mode = Mode(state.range(3));
  const Sequence seq = make_sequence(n, m_eq, m_in, 42);
  rpc::qp::QpSolver solver(n, m_eq, m_in);
  solver.set_hessian(seq.G);
  Eigen::VectorXi guess = Eigen::VectorXi::Zero(m_in);
  size_t k = 0;
  double iters = 0.0, changes = 0.0, solves = 0.0;
  for (auto _ : state) {
    const VectorXd& g0 = seq.g0[k % seq.g0.size()];
    const VectorXd& ci0 = seq.ci0[k % seq.ci0.size()];
    const rpc::qp::QpResult* r = nullptr;
    if (mode == kCold) {
      r = &solver.solve(seq.G, g0, seq.CE, seq.ce0, seq.CI, ci0);
    } else if (mode == kReuseG) {
      r = &solver.solve(g0, seq.CE, seq.ce0, seq.CI, ci0);
    } else {
      r = &solver.solve(g0, seq.CE, seq.ce0, seq.CI, ci0, guess);
      guess = r->active_in;
    }
    if (!r->optimal()) state.SkipWithError(r->message);
    benchmark::DoNotOptimize(r->x.data());
    iters += r->iterations;
    changes += r->active_set_changes;
    solves += 1.0;
    ++k;
  }
  state.counters["iterations"] = iters / solves;
  state.counters["as_changes"] = changes / solves;
  state.counters["active"] = double(solver.result().num_active);
}

void Sizes(benchmark::internal::Benchmark* b) {
  for (int mode = 0; mode < 3; ++mode) {
    b->Args({45, 8, 36, mode});    // humanoid IHWBC: 33 qddot + 12 forces
    b->Args({18, 6, 20, mode});    // quadruped WBIC QP: 6 fb + 12 forces
    b->Args({60, 40, 80, mode});   // largest test size
    b->Args({120, 0, 200, mode});  // convex MPC: horizon 10 x 12 forces
  }
  b->ArgNames({"n", "m_eq", "m_in", "mode"});
  b->Unit(benchmark::kMicrosecond);
}

BENCHMARK(BM_Qp)->Apply(Sizes);

}  // namespace

BENCHMARK_MAIN();
