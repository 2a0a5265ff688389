// Warm start (Hessian reuse + active-set guess) and the no-allocation guarantee.
#include <gtest/gtest.h>

#include <random>

#include "alloc_counter.hpp"
#include "qp_test_problems.hpp"
#include "rpc/qp/qp_solver.hpp"

namespace rpc::qp::test {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// A sequence of nearby problems as in a control loop: same G and constraint matrices,
// g0 and ci0 drifting by ~1% per tick.
struct Drift {
  VectorXd dg, dc;
};

Drift random_drift(std::mt19937& rng, const QpProblem& p) {
  Drift d;
  d.dg =
      0.01 * p.g0.norm() / std::sqrt(double(p.g0.size())) * random_matrix(rng, int(p.g0.size()), 1);
  d.dc = 0.002 * random_matrix(rng, int(p.ci0.size()), 1);
  return d;
}

TEST(QpWarmStart, ReducesIterationsOnNearbyProblemsWithSameSolution) {
  std::mt19937 rng(77);
  const int n = 45, m_eq = 8, m_in = 36;  // humanoid IHWBC size
  QpProblem p = random_feasible_problem(rng, n, m_eq, m_in);
  QpSolver cold(n, m_eq, m_in), warm(n, m_eq, m_in);
  ASSERT_EQ(warm.set_hessian(p.G), QpStatus::Optimal);
  Eigen::VectorXi guess = Eigen::VectorXi::Zero(m_in);
  int cold_iters = 0, warm_iters = 0, warm_single_pass = 0;
  const int ticks = 100;
  for (int k = 0; k < ticks; ++k) {
    const Drift d = random_drift(rng, p);
    p.g0 += d.dg;
    p.ci0 += d.dc.cwiseAbs();  // loosening keeps the problem feasible
    const QpResult& rc = cold.solve(p.G, p.g0, p.CE, p.ce0, p.CI, p.ci0);
    ASSERT_EQ(rc.status, QpStatus::Optimal);
    const QpResult& rw = warm.solve(p.g0, p.CE, p.ce0, p.CI, p.ci0, guess);
    ASSERT_EQ(rw.status, QpStatus::Optimal);
    EXPECT_LE((rw.x - rc.x).norm(), 1e-9 * (1.0 + rc.x.norm())) << "tick " << k;
    EXPECT_LE((rw.lambda_in - rc.lambda_in).norm(), 1e-8 * (1.0 + rc.lambda_in.norm()));
    if (k > 0) {  // the first warm solve starts from an empty guess (= cold)
      cold_iters += rc.iterations;
      warm_iters += rw.iterations;
      warm_single_pass += rw.iterations == 1 ? 1 : 0;
    }
    guess = rw.active_in;
  }
  EXPECT_LT(warm_iters, cold_iters / 2) << "warm " << warm_iters << " cold " << cold_iters;
  EXPECT_GT(warm_single_pass, ticks / 2);
}

TEST(QpWarmStart, WrongGuessStillGivesTheOptimum) {
  std::mt19937 rng(78);
  for (int trial = 0; trial < 20; ++trial) {
    const QpProblem p = random_feasible_problem(rng, 30, 10, 50);
    QpSolver s(30, 10, 50);
    const VectorXd x_cold = s.solve(p.G, p.g0, p.CE, p.ce0, p.CI, p.ci0).x;
    Eigen::VectorXi guess(50);
    for (int j = 0; j < 50; ++j) guess(j) = int(rng() % 2);  // random half of the rows
    const QpResult& r = s.solve(p.g0, p.CE, p.ce0, p.CI, p.ci0, guess);
    ASSERT_EQ(r.status, QpStatus::Optimal) << r.message;
    EXPECT_LE((r.x - x_cold).norm(), 1e-9 * (1.0 + x_cold.norm()));
    const KktResiduals k = kkt_residuals(p, r);
    EXPECT_LE(k.stationarity, 1e-10 * k.scale);
    EXPECT_LE(k.inequality, 1e-10 * k.scale);
  }
}

TEST(QpWarmStart, HessianReuseMatchesFullSolve) {
  std::mt19937 rng(79);
  const QpProblem p = random_feasible_problem(rng, 18, 0, 20);  // quadruped WBIC size
  QpSolver a(18, 0, 20), b(18, 0, 20);
  const VectorXd xa = a.solve(p.G, p.g0, p.CE, p.ce0, p.CI, p.ci0).x;
  ASSERT_EQ(b.set_hessian(p.G), QpStatus::Optimal);
  EXPECT_LE((b.solve(p.g0, p.CE, p.ce0, p.CI, p.ci0).x - xa).norm(), 1e-13 * (1 + xa.norm()));
}

void expect_no_allocation(int n, int m_eq, int m_in, unsigned seed) {
  std::mt19937 rng(seed);
  const QpProblem p = random_feasible_problem(rng, n, m_eq, m_in);
  QpProblem infeasible = p;
  infeasible.CI.row(0) = -p.CI.row(1);
  infeasible.ci0(0) = -p.ci0(1) - 1.0;
  QpProblem nan = p;
  nan.g0(0) = std::numeric_limits<double>::quiet_NaN();
  QpSolver s(n, m_eq, m_in);
  Eigen::VectorXi guess = Eigen::VectorXi::Zero(m_in);
  {
    rpc::test::AllocGuard guard;
    const QpResult& r1 = s.solve(p.G, p.g0, p.CE, p.ce0, p.CI, p.ci0);
    EXPECT_EQ(r1.status, QpStatus::Optimal);
    guess = r1.active_in;  // same size: a copy without allocation
    EXPECT_EQ(s.set_hessian(p.G), QpStatus::Optimal);
    EXPECT_EQ(s.solve(p.g0, p.CE, p.ce0, p.CI, p.ci0).status, QpStatus::Optimal);
    EXPECT_EQ(s.solve(p.g0, p.CE, p.ce0, p.CI, p.ci0, guess).status, QpStatus::Optimal);
    EXPECT_EQ(
        s.solve(infeasible.g0, infeasible.CE, infeasible.ce0, infeasible.CI, infeasible.ci0).status,
        QpStatus::Infeasible);
    EXPECT_EQ(s.solve(nan.g0, nan.CE, nan.ce0, nan.CI, nan.ci0).status, QpStatus::InvalidInput);
    EXPECT_EQ(guard.count(), 0u) << "n=" << n;
  }
}

TEST(QpRealTime, SolveDoesNotAllocate) {
  expect_no_allocation(45, 8, 36, 1);    // humanoid IHWBC
  expect_no_allocation(18, 0, 20, 2);    // quadruped WBIC
  expect_no_allocation(60, 40, 80, 3);   // largest KKT-test size
  expect_no_allocation(120, 0, 200, 4);  // MPC
}

TEST(QpRealTime, AllocationCounterSeesAllocations) {
  // Guard against a vacuous pass: constructing a solver allocates and is counted.
  rpc::test::AllocGuard guard;
  QpSolver s(10, 2, 5);
  EXPECT_GT(guard.count(), 0u);
}

}  // namespace
}  // namespace rpc::qp::test
