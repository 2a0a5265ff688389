// TreeInverse (sparse L'L factorisation of a tree's mass matrix) against a dense
// Cholesky inverse on the three robots, and its refusals.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>

#include "rpc/wbc/tree_inverse.hpp"
#include "wbc_fixtures.hpp"

namespace rpc::wbc {
namespace {

void expect_inverse(const std::string& robot, bool floating) {
  auto rs = test::load_robot(robot, floating);
  Eigen::VectorXd q = rpc::model::neutral_configuration(rs->model());
  for (int i = floating ? 7 : 0; i < rs->nq(); ++i) q(i) += 0.3 * std::sin(1.0 + i);
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(rs->nv());
  rs->update(q, v);
  const Eigen::MatrixXd& M = rs->mass_matrix();
  const int n = rs->nv();
  TreeInverse ti(rs->model().dof_parent());
  ASSERT_TRUE(ti.valid());
  Eigen::MatrixXd Minv = Eigen::MatrixXd::Zero(n, n);
  ASSERT_TRUE(ti.compute(M, Minv)) << robot;
  const Eigen::MatrixXd ref = M.llt().solve(Eigen::MatrixXd::Identity(n, n));
  EXPECT_LT((Minv - ref).norm(), 1e-11 * ref.norm()) << robot;
  EXPECT_LT((M * Minv - Eigen::MatrixXd::Identity(n, n)).norm(), 1e-10) << robot;
  EXPECT_EQ((Minv - Minv.transpose()).norm(), 0.0);
  // An entry off the tree pattern (two dofs on different branches): refused, Minv untouched.
  int a = -1, b = -1;
  const auto& par = rs->model().dof_parent();
  for (int i = 1; i < n && a < 0; ++i) {
    for (int j = 0; j < i && a < 0; ++j) {
      bool anc = false;
      for (int k = par[i]; k >= 0; k = par[k]) anc = anc || k == j;
      if (!anc) a = i, b = j;
    }
  }
  if (a >= 0) {
    EXPECT_EQ(M(a, b), 0.0);
    Eigen::MatrixXd M2 = M;
    M2(a, b) = M2(b, a) = 1e-3;
    Eigen::MatrixXd keep = Eigen::MatrixXd::Constant(n, n, 7.0);
    EXPECT_FALSE(ti.compute(M2, keep));
    EXPECT_EQ(keep, Eigen::MatrixXd::Constant(n, n, 7.0));
  }
  Eigen::MatrixXd M3 = M;  // not positive definite
  M3(n - 1, n - 1) = -1.0;
  Eigen::MatrixXd keep = Eigen::MatrixXd::Zero(n, n);
  EXPECT_FALSE(ti.compute(M3, keep));
}

TEST(TreeInverse, HumanoidMatchesDenseInverse) { expect_inverse("humanoid", true); }
TEST(TreeInverse, QuadrupedMatchesDenseInverse) { expect_inverse("quadruped", true); }
TEST(TreeInverse, ArmMatchesDenseInverse) { expect_inverse("arm", false); }

TEST(TreeInverse, ChainAndParentOrderChecks) {
  EXPECT_FALSE(TreeInverse({-1, 2, 0}).valid());  // a parent after its child
  TreeInverse chain({-1, 0, 1});                   // a chain: every M is tree-structured
  Eigen::Matrix3d A;
  A << 4, 1, 0.5, 1, 3, 0.2, 0.5, 0.2, 2;
  Eigen::MatrixXd M = A, Minv = Eigen::MatrixXd::Zero(3, 3);
  ASSERT_TRUE(chain.compute(M, Minv));
  EXPECT_LT((Minv - A.inverse()).norm(), 1e-14);
  TreeInverse star({-1, 0, 0});  // 1 and 2 on different branches: M(2, 1) must be 0
  EXPECT_FALSE(star.compute(M, Minv));
  M(2, 1) = M(1, 2) = 0.0;
  ASSERT_TRUE(star.compute(M, Minv));
  EXPECT_LT((Minv - M.inverse()).norm(), 1e-14);
}

}  // namespace
}  // namespace rpc::wbc
