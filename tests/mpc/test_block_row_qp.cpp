// BlockRowQpSolver (range-space Goldfarb-Idnani) against rpc::qp::QpSolver (null-space
// Goldfarb-Idnani) and against the KKT conditions, on seeded random feasible problems whose
// rows touch one 3- or 6-variable block each (the condensed MPC's structure).
#include <gtest/gtest.h>

#include <random>

#include "alloc_counter.hpp"
#include "rpc/mpc/block_row_qp.hpp"
#include "rpc/qp/qp_solver.hpp"

namespace rpc::mpc {
namespace {

using rpc::qp::QpStatus;

struct Problem {
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
  QpRows rows;
  Eigen::MatrixXd CI;  // dense copy for rpc::qp (m x n)
  Eigen::VectorXd ci0;
};

Problem random_problem(std::mt19937& rng, int blocks, int block, int rows_per_block) {
  std::normal_distribution<double> N01(0.0, 1.0);
  std::uniform_real_distribution<double> U01(0.0, 1.0);
  const int n = blocks * block, m = blocks * rows_per_block;
  Problem p;
  const Eigen::MatrixXd X = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return N01(rng); });
  p.H = X * X.transpose() / n + 0.1 * Eigen::MatrixXd::Identity(n, n);
  p.g = Eigen::VectorXd::NullaryExpr(n, [&] { return 3.0 * N01(rng); });
  const Eigen::VectorXd x_feas = Eigen::VectorXd::NullaryExpr(n, [&] { return N01(rng); });
  p.rows = QpRows(m);
  p.rows.count = m;
  p.CI = Eigen::MatrixXd::Zero(m, n);
  p.ci0 = Eigen::VectorXd::Zero(m);
  for (int i = 0; i < m; ++i) {
    const int o = (i / rows_per_block) * block;
    p.rows.offset(i) = o;
    p.rows.width(i) = block;
    for (int j = 0; j < block; ++j) p.rows.coeff(j, i) = N01(rng);
    // Half of the rows pass through x_feas (tight), the rest with a random slack.
    const double slack = U01(rng) < 0.5 ? 0.0 : U01(rng);
    p.rows.lower(i) = p.rows.coeff.col(i).head(block).dot(x_feas.segment(o, block)) - slack;
    p.CI.row(i).segment(o, block) = p.rows.coeff.col(i).head(block).transpose();
    p.ci0(i) = -p.rows.lower(i);
  }
  return p;
}

void expect_kkt(const Problem& p, const BlockRowQpResult& r, const std::string& what) {
  const int n = static_cast<int>(p.H.rows()), m = p.rows.count;
  const Eigen::VectorXd x = r.x.head(n), lam = r.lambda.head(m);
  const double scale = 1.0 + p.g.lpNorm<Eigen::Infinity>() + (p.H * x).lpNorm<Eigen::Infinity>();
  EXPECT_LE((p.H * x + p.g - p.CI.transpose() * lam).lpNorm<Eigen::Infinity>(), 1e-9 * scale)
      << what;
  const Eigen::VectorXd slack = p.CI * x + p.ci0;
  EXPECT_GE(slack.minCoeff(), -1e-9 * scale) << what;
  EXPECT_GE(lam.minCoeff(), 0.0) << what;
  EXPECT_LE(slack.cwiseProduct(lam).cwiseAbs().maxCoeff(), 1e-9 * scale * (1.0 + lam.maxCoeff()))
      << what;
  EXPECT_NEAR(r.objective, 0.5 * x.dot(p.H * x) + p.g.dot(x), 1e-9 * scale) << what;
}

TEST(BlockRowQp, MatchesDenseGoldfarbIdnaniOnRandomBlockProblems) {
  int with_active = 0;
  for (int seed = 0; seed < 120; ++seed) {
    std::mt19937 rng(500 + seed);
    const int block = seed % 2 == 0 ? 3 : 6;
    const int blocks = 1 + seed % 20;
    const int rows_per_block = block == 3 ? 5 : 17;
    Problem p = random_problem(rng, blocks, block, rows_per_block);
    const int n = static_cast<int>(p.H.rows()), m = p.rows.count;
    const std::string what = "seed " + std::to_string(seed) + " n=" + std::to_string(n);

    rpc::qp::QpSolver dense(n, 0, m);
    const Eigen::MatrixXd CE(0, n);
    const Eigen::VectorXd ce0(0);
    const rpc::qp::QpResult& ref = dense.solve(p.H, p.g, CE, ce0, p.CI, p.ci0);
    ASSERT_EQ(ref.status, QpStatus::Optimal) << what;

    BlockRowQpSolver solver(n + 3, m + 2);  // larger than needed: sizes are maxima
    Eigen::MatrixXd H = p.H;
    const BlockRowQpResult& r = solver.solve(H, p.g, p.rows);
    ASSERT_EQ(r.status, QpStatus::Optimal) << what << ": " << r.message;
    EXPECT_LE((r.x.head(n) - ref.x).lpNorm<Eigen::Infinity>(), 1e-8 * (1.0 + ref.x.norm())) << what;
    EXPECT_NEAR(r.objective, ref.objective, 1e-8 * (1.0 + std::abs(ref.objective))) << what;
    expect_kkt(p, r, what);
    if (r.num_active > 0) ++with_active;
  }
  EXPECT_GT(with_active, 100);  // the generator exercises the active-set logic
}

TEST(BlockRowQp, ExactWarmStartConfirmsOptimumInOnePass) {
  for (int seed = 0; seed < 30; ++seed) {
    std::mt19937 rng(900 + seed);
    Problem p = random_problem(rng, 10, 3, 5);
    const int n = static_cast<int>(p.H.rows()), m = p.rows.count;
    BlockRowQpSolver solver(n, m);
    Eigen::MatrixXd H = p.H;
    const BlockRowQpResult cold = solver.solve(H, p.g, p.rows);
    ASSERT_EQ(cold.status, QpStatus::Optimal);
    H = p.H;
    const std::vector<std::uint8_t> guess = cold.active;
    const BlockRowQpResult& warm = solver.solve(H, p.g, p.rows, guess.data());
    ASSERT_EQ(warm.status, QpStatus::Optimal);
    EXPECT_EQ(warm.iterations, 1) << "seed " << seed;
    EXPECT_LE(warm.iterations, cold.iterations);
    EXPECT_LE((warm.x.head(n) - cold.x.head(n)).lpNorm<Eigen::Infinity>(), 1e-9);
  }
}

TEST(BlockRowQp, WrongWarmStartStillReachesTheColdOptimum) {
  std::mt19937 rng(77);
  Problem p = random_problem(rng, 12, 3, 5);
  const int n = static_cast<int>(p.H.rows()), m = p.rows.count;
  BlockRowQpSolver solver(n, m);
  Eigen::MatrixXd H = p.H;
  const BlockRowQpResult cold = solver.solve(H, p.g, p.rows);
  std::vector<std::uint8_t> guess(static_cast<std::size_t>(m), 1);  // everything active
  H = p.H;
  const BlockRowQpResult& warm = solver.solve(H, p.g, p.rows, guess.data());
  ASSERT_EQ(warm.status, QpStatus::Optimal);
  EXPECT_LE((warm.x.head(n) - cold.x.head(n)).lpNorm<Eigen::Infinity>(), 1e-8);
}

TEST(BlockRowQp, ReportsInfeasibleNotDefiniteAndInvalidInput) {
  BlockRowQpSolver solver(3, 4);
  QpRows rows(4);
  rows.count = 2;
  for (int i = 0; i < 2; ++i) {
    rows.offset(i) = 0;
    rows.width(i) = 3;
  }
  rows.coeff.col(0).head<3>() << 1, 0, 0;  // x0 >= 1
  rows.lower(0) = 1.0;
  rows.coeff.col(1).head<3>() << -1, 0, 0;  // x0 <= 0
  rows.lower(1) = 0.0;
  Eigen::MatrixXd H = Eigen::MatrixXd::Identity(3, 3);
  const Eigen::VectorXd g = Eigen::VectorXd::Zero(3);
  EXPECT_EQ(solver.solve(H, g, rows).status, QpStatus::Infeasible);
  H = -Eigen::MatrixXd::Identity(3, 3);
  EXPECT_EQ(solver.solve(H, g, rows).status, QpStatus::NotPositiveDefinite);
  H = Eigen::MatrixXd::Identity(3, 3);
  Eigen::VectorXd bad = g;
  bad(1) = std::nan("");
  EXPECT_EQ(solver.solve(H, bad, rows).status, QpStatus::InvalidInput);
  H = Eigen::MatrixXd::Identity(3, 3);
  H(2, 0) = std::nan("");  // lower triangle
  EXPECT_EQ(solver.solve(H, g, rows).status, QpStatus::NotPositiveDefinite);
  rows.offset(1) = 1;  // 1 + 3 > n
  H = Eigen::MatrixXd::Identity(3, 3);
  EXPECT_EQ(solver.solve(H, g, rows).status, QpStatus::InvalidInput);
}

TEST(BlockRowQp, SolveDoesNotAllocate) {
  std::mt19937 rng(3);
  Problem p = random_problem(rng, 20, 6, 17);  // 120 variables, 340 rows
  const int n = static_cast<int>(p.H.rows());
  BlockRowQpSolver solver(n, p.rows.count);
  Eigen::MatrixXd H = p.H;
  const std::vector<std::uint8_t> guess = solver.solve(H, p.g, p.rows).active;
  H = p.H;
  std::size_t allocations = 0;
  {
    rpc::test::AllocGuard guard;
    solver.solve(H, p.g, p.rows, guess.data());
    allocations = guard.count();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(solver.result().status, QpStatus::Optimal);
}

}  // namespace
}  // namespace rpc::mpc
