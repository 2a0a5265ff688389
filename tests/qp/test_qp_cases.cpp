// Closed-form, degenerate, infeasible and invalid-input cases.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "qp_test_problems.hpp"
#include "rpc/qp/qp_solver.hpp"

namespace rpc::qp::test {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kTol = 1e-12;  // small well-conditioned problems: exact up to round-off

QpProblem empty_problem(int n, int m_eq, int m_in) {
  QpProblem p;
  p.G = MatrixXd::Identity(n, n);
  p.g0 = VectorXd::Zero(n);
  p.CE = MatrixXd::Zero(m_eq, n);
  p.ce0 = VectorXd::Zero(m_eq);
  p.CI = MatrixXd::Zero(m_in, n);
  p.ci0 = VectorXd::Zero(m_in);
  return p;
}

const QpResult& solve(QpSolver& s, const QpProblem& p) {
  return s.solve(p.G, p.g0, p.CE, p.ce0, p.CI, p.ci0);
}

TEST(QpClosedForm, UnconstrainedIsNewtonStep) {
  std::mt19937 rng(7);
  QpProblem p = random_feasible_problem(rng, 12, 0, 0);
  QpSolver s(12, 0, 0);
  const QpResult& r = solve(s, p);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  const VectorXd x_ref = -p.G.ldlt().solve(p.g0);
  EXPECT_LE((r.x - x_ref).norm(), 1e-12 * x_ref.norm());
  EXPECT_EQ(r.num_active, 0);
  const double f_ref = 0.5 * p.g0.dot(x_ref);  // = -1/2 g0' G^{-1} g0
  EXPECT_NEAR(r.objective, f_ref, 1e-12 * std::abs(f_ref));
}

TEST(QpClosedForm, SingleEqualityByHand) {
  // min 1/2 (x1^2 + x2^2)  s.t. x1 + x2 - 1 = 0  ->  x = (1/2, 1/2), mu = 1/2.
  QpProblem p = empty_problem(2, 1, 0);
  p.CE << 1.0, 1.0;
  p.ce0 << -1.0;
  QpSolver s(2, 1, 0);
  const QpResult& r = solve(s, p);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  EXPECT_NEAR(r.x(0), 0.5, kTol);
  EXPECT_NEAR(r.x(1), 0.5, kTol);
  EXPECT_NEAR(r.lambda_eq(0), 0.5, kTol);
  EXPECT_NEAR(r.objective, 0.25, kTol);
}

TEST(QpClosedForm, BoxConstrainedDiagonalIsClippedSolution) {
  const int n = 20;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ud(-1.0, 1.0);
  QpProblem p = empty_problem(n, 0, 2 * n);
  VectorXd lo(n), hi(n), dg(n);
  for (int i = 0; i < n; ++i) {
    dg(i) = 0.5 + std::abs(ud(rng));
    p.g0(i) = 3.0 * ud(rng);
    lo(i) = -0.5 + 0.3 * ud(rng);
    hi(i) = lo(i) + 0.2 + std::abs(ud(rng));
  }
  p.G = dg.asDiagonal();
  p.CI.topRows(n) = MatrixXd::Identity(n, n);  //  x - lo >= 0
  p.ci0.head(n) = -lo;
  p.CI.bottomRows(n) = -MatrixXd::Identity(n, n);  // hi - x >= 0
  p.ci0.tail(n) = hi;
  QpSolver s(n, 0, 2 * n);
  const QpResult& r = solve(s, p);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  int clipped = 0;
  for (int i = 0; i < n; ++i) {
    const double free_min = -p.g0(i) / dg(i);
    const double xi = std::min(hi(i), std::max(lo(i), free_min));
    EXPECT_NEAR(r.x(i), xi, kTol) << i;
    // Multipliers: lambda_lo = d lo + g0 when clipped low, lambda_hi = -(d hi + g0) when high.
    const double lam_lo = free_min < lo(i) ? dg(i) * lo(i) + p.g0(i) : 0.0;
    const double lam_hi = free_min > hi(i) ? -(dg(i) * hi(i) + p.g0(i)) : 0.0;
    EXPECT_NEAR(r.lambda_in(i), lam_lo, kTol) << i;
    EXPECT_NEAR(r.lambda_in(n + i), lam_hi, kTol) << i;
    clipped += (free_min < lo(i) || free_min > hi(i)) ? 1 : 0;
  }
  EXPECT_GT(clipped, 3);  // the case must actually clip
}

TEST(QpDegenerate, DuplicatedInequalitiesGiveSameSolution) {
  std::mt19937 rng(21);
  const QpProblem base = random_feasible_problem(rng, 10, 2, 12);
  QpSolver s0(10, 2, 12);
  const VectorXd x0 = solve(s0, base).x;
  ASSERT_GT(s0.result().num_active, 2);
  // Every inequality three times.
  QpProblem dup = base;
  dup.CI = MatrixXd(36, 10);
  dup.ci0 = VectorXd(36);
  dup.CI << base.CI, base.CI, 2.0 * base.CI;  // the third copy scaled: same half-space
  dup.ci0 << base.ci0, base.ci0, 2.0 * base.ci0;
  QpSolver s1(10, 2, 36);
  const QpResult& r = solve(s1, dup);
  ASSERT_EQ(r.status, QpStatus::Optimal) << r.message;
  EXPECT_LE((r.x - x0).norm(), 1e-9 * (1.0 + x0.norm()));
  const KktResiduals k = kkt_residuals(dup, r);
  EXPECT_LE(k.stationarity, 1e-10 * k.scale);
  EXPECT_LE(k.dual, 0.0);
}

TEST(QpDegenerate, LinearlyDependentConsistentEqualities) {
  std::mt19937 rng(31);
  const QpProblem base = random_feasible_problem(rng, 8, 3, 6);
  QpProblem dep = base;
  dep.CE = MatrixXd(5, 8);
  dep.ce0 = VectorXd(5);
  dep.CE << base.CE, base.CE.row(0) + 2.0 * base.CE.row(1), base.CE.row(2);
  dep.ce0 << base.ce0, base.ce0(0) + 2.0 * base.ce0(1), base.ce0(2);
  QpSolver s0(8, 3, 6), s1(8, 5, 6);
  const VectorXd x0 = solve(s0, base).x;
  const QpResult& r = solve(s1, dep);
  ASSERT_EQ(r.status, QpStatus::Optimal) << r.message;
  EXPECT_LE((r.x - x0).norm(), 1e-9 * (1.0 + x0.norm()));
  EXPECT_EQ(r.lambda_eq(3), 0.0);  // skipped rows carry no multiplier
  EXPECT_EQ(r.lambda_eq(4), 0.0);
  const KktResiduals k = kkt_residuals(dep, r);
  EXPECT_LE(k.stationarity, 1e-10 * k.scale);
  EXPECT_LE(k.equality, 1e-10 * k.scale);
}

TEST(QpDegenerate, ZeroEqualityRowsAreSkippedOrInfeasible) {
  // The WBCs keep inactive-contact rows as zero rows (0 x + 0 = 0): skipped
  // without a factorisation step, same solution; 0 x + 1 = 0 is infeasible.
  std::mt19937 rng(33);
  const QpProblem base = random_feasible_problem(rng, 8, 3, 6);
  QpProblem zero = base;
  zero.CE = MatrixXd::Zero(5, 8);
  zero.ce0 = VectorXd::Zero(5);
  zero.CE.topRows(3) = base.CE;
  zero.ce0.head(3) = base.ce0;
  QpSolver s0(8, 3, 6), s1(8, 5, 6);
  const VectorXd x0 = solve(s0, base).x;
  const QpResult& r = solve(s1, zero);
  ASSERT_EQ(r.status, QpStatus::Optimal) << r.message;
  EXPECT_LE((r.x - x0).norm(), 1e-12 * (1.0 + x0.norm()));
  EXPECT_EQ(r.lambda_eq(3), 0.0);
  zero.ce0(4) = 1.0;
  const QpResult& bad = solve(s1, zero);
  EXPECT_EQ(bad.status, QpStatus::Infeasible);
  EXPECT_TRUE(bad.blocking_is_equality);
  EXPECT_EQ(bad.blocking_index, 4);
}

TEST(QpDegenerate, ActiveConstraintWithZeroMultiplier) {
  // min 1/2 ||x - c||^2 with c exactly on x1 <= 1 and on x2 >= 0 (weakly active rows).
  QpProblem p = empty_problem(3, 0, 3);
  const VectorXd c = (VectorXd(3) << 1.0, 0.0, 0.7).finished();
  p.g0 = -c;
  p.CI << -1.0, 0.0, 0.0,  // 1 - x1 >= 0
      0.0, 1.0, 0.0,       // x2 >= 0
      1.0, 1.0, 0.0;       // x1 + x2 - 1 >= 0  (also through c)
  p.ci0 << 1.0, 0.0, -1.0;
  QpSolver s(3, 0, 3);
  const QpResult& r = solve(s, p);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  EXPECT_LE((r.x - c).norm(), kTol);
  EXPECT_LE(r.lambda_in.cwiseAbs().maxCoeff(), kTol);
}

TEST(QpDegenerate, ManyRowsThroughTheOptimalVertex) {
  // Optimum at the vertex (1, 1) of x1 <= 1, x2 <= 1 with three more rows through it.
  QpProblem p = empty_problem(2, 0, 5);
  p.g0 << -3.0, -2.0;
  p.CI << -1, 0, 0, -1, -1, -1, -2, -1, -1, -3;
  p.ci0 << 1, 1, 2, 3, 4;
  QpSolver s(2, 0, 5);
  const QpResult& r = solve(s, p);
  ASSERT_EQ(r.status, QpStatus::Optimal) << r.message;
  EXPECT_NEAR(r.x(0), 1.0, kTol);
  EXPECT_NEAR(r.x(1), 1.0, kTol);
  const KktResiduals k = kkt_residuals(p, r);
  EXPECT_LE(k.stationarity, kTol);
  EXPECT_LE(k.dual, 0.0);
  EXPECT_LE(k.complementarity, kTol);
}

TEST(QpInfeasible, ContradictoryInequalitiesReported) {
  // x1 >= 1 and x1 <= 0.
  QpProblem p = empty_problem(3, 0, 2);
  p.CI << 1, 0, 0, -1, 0, 0;
  p.ci0 << -1, 0;
  QpSolver s(3, 0, 2);
  const QpResult& r = solve(s, p);
  EXPECT_EQ(r.status, QpStatus::Infeasible);
  EXPECT_FALSE(r.blocking_is_equality);
  EXPECT_TRUE(r.blocking_index == 0 || r.blocking_index == 1);
}

TEST(QpInfeasible, EmptyTriangleReported) {
  // x1 + x2 >= 2, x1 <= 0.5, x2 <= 0.5: pairwise compatible, jointly infeasible.
  QpProblem p = empty_problem(2, 0, 3);
  p.CI << 1, 1, -1, 0, 0, -1;
  p.ci0 << -2, 0.5, 0.5;
  QpSolver s(2, 0, 3);
  EXPECT_EQ(solve(s, p).status, QpStatus::Infeasible);
  EXPECT_GE(s.result().blocking_index, 0);
}

TEST(QpInfeasible, InconsistentEqualitiesReported) {
  QpProblem p = empty_problem(3, 2, 0);
  p.CE << 1, 1, 0, 2, 2, 0;  // x1 + x2 = 1 and x1 + x2 = 2
  p.ce0 << -1, -4;
  QpSolver s(3, 2, 0);
  const QpResult& r = solve(s, p);
  EXPECT_EQ(r.status, QpStatus::Infeasible);
  EXPECT_TRUE(r.blocking_is_equality);
  EXPECT_EQ(r.blocking_index, 1);
}

TEST(QpInfeasible, EqualityAgainstInequalityReported) {
  QpProblem p = empty_problem(2, 1, 1);
  p.CE << 1, 0;  // x1 = 1
  p.ce0 << -1;
  p.CI << -1, 0;  // x1 <= 0
  p.ci0 << 0;
  QpSolver s(2, 1, 1);
  const QpResult& r = solve(s, p);
  EXPECT_EQ(r.status, QpStatus::Infeasible);
  EXPECT_FALSE(r.blocking_is_equality);
  EXPECT_EQ(r.blocking_index, 0);
}

TEST(QpInfeasible, RandomProblemWithCutOffHalfSpace) {
  // A feasible WBC-size problem plus a row that contradicts an existing one.
  std::mt19937 rng(41);
  QpProblem p = random_feasible_problem(rng, 30, 10, 40);
  p.CI.row(39) = -p.CI.row(3);
  p.ci0(39) = -p.ci0(3) - 1.0;  // -(a'x + b) - 1 >= 0 contradicts a'x + b >= 0
  QpSolver s(30, 10, 40);
  EXPECT_EQ(solve(s, p).status, QpStatus::Infeasible);
}

TEST(QpInvalid, NanAndSizeAndDefiniteness) {
  QpProblem p = empty_problem(3, 1, 1);
  p.CE << 1, 0, 0;
  p.CI << 0, 1, 0;
  QpSolver s(3, 1, 1);
  ASSERT_EQ(solve(s, p).status, QpStatus::Optimal);

  QpProblem bad = p;
  bad.g0(1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(solve(s, bad).status, QpStatus::InvalidInput);
  bad = p;
  bad.CI(0, 2) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(solve(s, bad).status, QpStatus::InvalidInput);
  bad = p;
  bad.G(2, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(solve(s, bad).status, QpStatus::InvalidInput);
  bad = p;
  bad.ci0 = VectorXd::Zero(2);  // wrong size
  EXPECT_EQ(solve(s, bad).status, QpStatus::InvalidInput);
  bad = p;
  bad.G(0, 1) = 0.5;  // not symmetric
  EXPECT_EQ(solve(s, bad).status, QpStatus::InvalidInput);
  bad = p;
  bad.G(1, 1) = -1.0;  // indefinite
  EXPECT_EQ(solve(s, bad).status, QpStatus::NotPositiveDefinite);
  bad.G(1, 1) = 0.0;  // singular (positive semidefinite only)
  EXPECT_EQ(solve(s, bad).status, QpStatus::NotPositiveDefinite);
  // No Hessian: solve without G after a failed set_hessian.
  EXPECT_EQ(s.solve(p.g0, p.CE, p.ce0, p.CI, p.ci0).status, QpStatus::InvalidInput);
  EXPECT_THROW(QpSolver(0, 0, 0), std::invalid_argument);
}

TEST(QpLimits, MaxIterationsReported) {
  std::mt19937 rng(51);
  const QpProblem p = random_feasible_problem(rng, 20, 0, 40);
  QpOptions opt;
  opt.max_iterations = 2;
  QpSolver s(20, 0, 40, opt);
  const QpResult& r = solve(s, p);
  ASSERT_GT(QpSolver(20, 0, 40).solve(p.G, p.g0, p.CE, p.ce0, p.CI, p.ci0).active_set_changes, 3);
  EXPECT_EQ(r.status, QpStatus::MaxIterations);
}

}  // namespace
}  // namespace rpc::qp::test
