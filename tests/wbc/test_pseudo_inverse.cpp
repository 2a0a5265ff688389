// PseudoInverse: the pivoted-Cholesky method (default) against the eigen one and
// against the Moore-Penrose conditions, on random PSD matrices of every rank.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "rpc/wbc/pseudo_inverse.hpp"

namespace rpc::wbc {
namespace {

TEST(PseudoInverse, CholeskyMatchesEigenAndPenroseConditions) {
  std::mt19937 rng(1);
  std::normal_distribution<double> n(0.0, 1.0);
  double worst = 0.0, worst_penrose = 0.0;
  for (int t = 0; t < 300; ++t) {
    const int d = 2 + t % 26, r = t % (d + 1);
    Eigen::MatrixXd B = Eigen::MatrixXd::Zero(d, std::max(r, 1));
    if (r > 0) B = Eigen::MatrixXd::NullaryExpr(d, r, [&] { return n(rng); });
    const Eigen::MatrixXd A = B * B.transpose();
    Eigen::MatrixXd P_chol(d, d), P_eig(d, d);
    PseudoInverse chol(d), eig(d, 1e-9, 1e-10, PseudoInverse::Method::kEigen);
    chol.compute(A, P_chol);
    ASSERT_TRUE(eig.compute(A, P_eig));
    EXPECT_EQ(chol.rank(), r);
    EXPECT_EQ(eig.rank(), r);
    worst = std::max(worst, (P_chol - P_eig).norm() / std::max(1.0, P_eig.norm()));
    // A A+ A = A, A+ A A+ = A+, symmetric.
    const double s = std::max(1.0, A.norm());
    worst_penrose = std::max(worst_penrose, (A * P_chol * A - A).norm() / s);
    worst_penrose = std::max(worst_penrose, (P_chol * A * P_chol - P_chol).norm() / std::max(1.0, P_chol.norm()));
    worst_penrose = std::max(worst_penrose, (P_chol - P_chol.transpose()).norm() / std::max(1.0, P_chol.norm()));
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(worst_penrose, 1e-9);
  std::printf("worst |chol - eig| %.3g, worst Penrose residual %.3g\n", worst, worst_penrose);
}

}  // namespace
}  // namespace rpc::wbc

namespace rpc::wbc {
namespace {

TEST(PseudoInverse, ApplyEqualsTheMatrixTimesTheVector) {
  std::mt19937 rng(2);
  std::normal_distribution<double> n(0.0, 1.0);
  double worst = 0.0;
  for (int t = 0; t < 200; ++t) {
    const int d = 1 + t % 26, r = t % (d + 1);
    Eigen::MatrixXd B = Eigen::MatrixXd::Zero(d, std::max(r, 1));
    if (r > 0) B = Eigen::MatrixXd::NullaryExpr(d, r, [&] { return n(rng); });
    const Eigen::MatrixXd A = B * B.transpose();
    const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(d, [&] { return n(rng); });
    for (const auto method : {PseudoInverse::Method::kPivotedCholesky, PseudoInverse::Method::kEigen}) {
      PseudoInverse p(d, 1e-9, 1e-10, method);
      Eigen::MatrixXd P(d, d);
      p.compute(A, P);
      Eigen::VectorXd x(d);
      p.factor(A);
      p.apply(b, x);
      worst = std::max(worst, (x - P * b).norm() / std::max(1.0, (P * b).norm()));
    }
  }
  EXPECT_LT(worst, 1e-10);
}

TEST(PseudoInverse, FactorTimesItsTransposeIsThePseudoInverse) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  double worst = 0.0;
  std::map<std::pair<int, bool>, PseudoInverse> reused;
  for (int d = 1; d <= 26; ++d) {
    reused.emplace(std::pair<int, bool>{d, false}, PseudoInverse(d));
    reused.emplace(std::pair<int, bool>{d, true}, PseudoInverse(d, 1e-9, 1e-10, PseudoInverse::Method::kEigen));
  }
  for (int t = 0; t < 400; ++t) {
    const int d = 1 + t % 26, r = t % (d + 1);
    Eigen::MatrixXd B = Eigen::MatrixXd::Zero(d, std::max(r, 1));
    if (r > 0) B = Eigen::MatrixXd::NullaryExpr(d, r, [&] { return n(rng); });
    const Eigen::MatrixXd A = B * B.transpose();
    for (const auto m : {PseudoInverse::Method::kPivotedCholesky, PseudoInverse::Method::kEigen}) {
      PseudoInverse q(d, 1e-9, 1e-10, m);
      Eigen::MatrixXd A_pinv(d, d), F = Eigen::MatrixXd::Constant(d, d, 7.0);
      q.compute(A, A_pinv);
      // One object per size and method, reused across the matrices: its workspace from
      // earlier calls must not matter.
      PseudoInverse& p = reused.at({d, m == PseudoInverse::Method::kEigen});
      const int k = p.compute_factor(A, F);
      EXPECT_EQ(k, r) << "d " << d;
      const Eigen::MatrixXd FFt = F.leftCols(k) * F.leftCols(k).transpose();
      worst = std::max(worst, (FFt - A_pinv).norm() / std::max(1.0, A_pinv.norm()));
    }
  }
  EXPECT_LT(worst, 1e-9);
}

}  // namespace
}  // namespace rpc::wbc
