// KKT conditions on seeded random feasible problems up to WBC scale.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "qp_test_problems.hpp"
#include "rpc/qp/qp_solver.hpp"

namespace rpc::qp::test {
namespace {

// Tolerances: KKT residuals are round-off of O(n^2) flops per rank-one update on O(1)..O(10)
// data with moderately conditioned G (observed <= 4e-14 relative over these seeds).
// 1e-10 relative leaves a margin of >1000x for accumulated rotations; a wrong multiplier,
// a missed constraint or a wrong step gives O(1) residuals.
constexpr double kRelTol = 1e-10;

void expect_kkt(const QpProblem& p, const QpResult& r, const std::string& what) {
  ASSERT_EQ(r.status, QpStatus::Optimal) << what << ": " << r.message;
  const KktResiduals k = kkt_residuals(p, r);
  const double lam = 1.0 + r.lambda_in.lpNorm<Eigen::Infinity>();
  EXPECT_LE(k.stationarity, kRelTol * k.scale) << what;
  EXPECT_LE(k.equality, kRelTol * k.scale) << what;
  EXPECT_LE(k.inequality, kRelTol * k.scale) << what;
  EXPECT_LE(k.dual, kRelTol * lam) << what;
  EXPECT_LE(k.complementarity, kRelTol * k.scale * lam) << what;
  // Active-set bookkeeping agrees with the multipliers.
  for (int j = 0; j < r.lambda_in.size(); ++j) {
    if (r.active_in(j) == 0) {
      EXPECT_EQ(r.lambda_in(j), 0.0) << what << " row " << j;
    }
  }
  // Reported objective is the objective at x.
  const double f = 0.5 * r.x.dot(p.G * r.x) + p.g0.dot(r.x);
  EXPECT_NEAR(r.objective, f, 1e-10 * (1.0 + std::abs(f))) << what;
}

TEST(QpKkt, RandomFeasibleProblemsUpToWbcScale) {
  int solved = 0, with_active = 0;
  for (int seed = 0; seed < 240; ++seed) {
    std::mt19937 rng(1000 + seed);
    std::uniform_int_distribution<int> dn(1, 60);
    const int n = seed < 40 ? 60 : dn(rng);  // 40 problems at full WBC scale
    const int m_eq = seed < 40 ? 40 : std::uniform_int_distribution<int>(0, (2 * n) / 3)(rng);
    const int m_in = seed < 40 ? 80 : std::uniform_int_distribution<int>(0, 80)(rng);
    const QpProblem p = random_feasible_problem(rng, n, m_eq, m_in);
    QpSolver solver(n, m_eq, m_in);
    const QpResult& r = solver.solve(p.G, p.g0, p.CE, p.ce0, p.CI, p.ci0);
    const std::string what = "seed " + std::to_string(seed) + " n=" + std::to_string(n) +
                             " m_eq=" + std::to_string(m_eq) + " m_in=" + std::to_string(m_in);
    expect_kkt(p, r, what);
    ++solved;
    if (r.num_active > m_eq) ++with_active;
  }
  EXPECT_EQ(solved, 240);
  // The generator must exercise the active-set logic, not only equality solves.
  EXPECT_GT(with_active, 200);
}

TEST(QpKkt, RandomProblemsWithOnlyInequalities) {
  for (int seed = 0; seed < 60; ++seed) {
    std::mt19937 rng(5000 + seed);
    const int n = 2 + seed % 30;
    const int m_in = 3 * n;  // more rows than variables: many corners
    const QpProblem p = random_feasible_problem(rng, n, 0, m_in);
    QpSolver solver(n, 0, m_in);
    expect_kkt(p, solver.solve(p.G, p.g0, p.CE, p.ce0, p.CI, p.ci0),
               "ineq seed " + std::to_string(seed));
  }
}

TEST(QpKkt, IllConditionedHessian) {
  // cond(G) = 1e6: round-off grows to ~cond * eps ~ 1e-10 relative; 1e-8 keeps a 100x margin.
  for (int seed = 0; seed < 30; ++seed) {
    std::mt19937 rng(7000 + seed);
    const int n = 10 + seed, m_eq = seed % 5, m_in = 2 * n;
    QpProblem p = random_feasible_problem(rng, n, m_eq, m_in);
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(random_matrix(rng, n, n));
    const Eigen::MatrixXd Q = qr.householderQ();
    Eigen::VectorXd ev(n);
    for (int i = 0; i < n; ++i) ev(i) = std::pow(10.0, -6.0 * i / (n - 1));
    p.G = Q * ev.asDiagonal() * Q.transpose();
    p.G = (0.5 * (p.G + p.G.transpose())).eval();
    QpSolver solver(n, m_eq, m_in);
    const QpResult& r = solver.solve(p.G, p.g0, p.CE, p.ce0, p.CI, p.ci0);
    ASSERT_EQ(r.status, QpStatus::Optimal) << seed;
    const KktResiduals k = kkt_residuals(p, r);
    const double lam = 1.0 + r.lambda_in.lpNorm<Eigen::Infinity>();
    EXPECT_LE(k.stationarity, 1e-8 * k.scale) << seed;
    EXPECT_LE(k.inequality, 1e-8 * k.scale) << seed;
    EXPECT_LE(k.dual, 1e-8 * lam) << seed;
    EXPECT_LE(k.complementarity, 1e-8 * k.scale * lam) << seed;
  }
}

}  // namespace
}  // namespace rpc::qp::test
