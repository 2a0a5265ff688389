// IHWBC: physical consistency of the QP solution on the humanoid and the arm.
//
// Tolerances: the QP equalities are met to ~1e-12 relative (Goldfarb-Idnani,
// feasibility_tol 1e-9 per unit-norm row); the dynamics residual is checked at
// 1e-8 absolute on O(400 N) generalized forces. Cone rows at -1e-9 * |F|.
#include <gtest/gtest.h>

#include <random>

#include "rpc/wbc/ihwbc.hpp"
#include "wbc_checks.hpp"
#include "wbc_fixtures.hpp"

namespace rpc::wbc {
namespace {

class IhwbcHumanoid : public ::testing::Test {
 protected:
  void SetUp() override {
    rs_ = test::load_robot("humanoid", true);
    q_ = test::humanoid_standing_q(*rs_);
    v_ = Eigen::VectorXd::Zero(rs_->nv());
    test::build_humanoid_tci(*rs_, tci_);
    rs_->update(q_, v_);
    test::hold_current(tci_, *rs_, q_, v_);
    wbc_ = std::make_unique<Ihwbc>(*rs_, tci_);
  }
  void tick() {
    rs_->update(q_, v_);
    tci_.update_all(*rs_, q_, v_);
    ASSERT_TRUE(wbc_->solve(*rs_, tci_, q_, v_)) << rpc::qp::to_string(wbc_->status());
  }
  void expect_consistent() {
    const Eigen::VectorXd r =
        test::dynamics_residual(*rs_, tci_, wbc_->actuation(), wbc_->qddot(),
                                wbc_->reaction_forces(), wbc_->internal_forces(), wbc_->torques());
    EXPECT_LT(r.cwiseAbs().maxCoeff(), 1e-8) << r.transpose();
    EXPECT_GE(test::min_cone_margin(tci_, wbc_->reaction_forces()),
              -1e-9 * wbc_->reaction_forces().norm());
    // Rolling knee: the internal constraint holds at the acceleration level and the
    // proximal (passive) rows are balanced by lambda alone (no motor torque there).
    for (const auto& c : tci_.internal_constraints()) {
      EXPECT_LT((c->jacobian() * wbc_->qddot() + c->jdot_v()).norm(), 1e-9);
    }
    // Newton: linear momentum rate = sum of contact forces + m g.
    const double m = rs_->data().mass;
    const Eigen::Vector3d com_acc = rs_->com_jacobian() * wbc_->qddot() + tci_.task("com").jdot_v();
    EXPECT_NEAR(test::total_vertical_force(tci_, wbc_->reaction_forces()),
                m * (com_acc.z() - rs_->model().gravity().z()), 1e-6 * m * 9.81);
  }

  std::unique_ptr<rpc::model::RobotSystem> rs_;
  Eigen::VectorXd q_, v_;
  TCIContainer tci_;
  std::unique_ptr<Ihwbc> wbc_;
};

TEST_F(IhwbcHumanoid, StaticDoubleSupport) {
  tick();
  expect_consistent();
  const double m = rs_->data().mass, g = 9.81;
  const Eigen::VectorXd& F = wbc_->reaction_forces();
  EXPECT_NEAR(test::total_vertical_force(tci_, F), m * g, 0.01 * m * g);
  // CoM task commands zero acceleration; the only competing terms are the
  // regularizations lambda_qddot, lambda_rf = 1e-6 against weight 100, so the
  // achieved CoM acceleration is below 1e-3 m/s^2.
  const Eigen::Vector3d com_acc = rs_->com_jacobian() * wbc_->qddot();
  EXPECT_LT(com_acc.norm(), 1e-3) << com_acc.transpose();
  // Passive proximal knees carry no motor torque: lambda equals their rows of
  // M qddot + nle - Jc^T F, and the distal motor carries both rows.
  const auto& act = wbc_->actuation();
  EXPECT_EQ(act.num_passive(), 2);
  EXPECT_EQ(wbc_->command().tau_ff.size(), act.num_actuated());
  // Standing symmetric: both feet share the weight.
  EXPECT_NEAR(F(2), F(8), 0.05 * m * g);
  // Integrator: the first tick starts at the measurement (v = 0), so
  // qd_des = qddot dt and q_des = q + qddot dt^2 exactly.
  const double dt = wbc_->integrator().config().dt;
  for (int k = 0; k < act.num_actuated(); ++k) {
    const double qdd = wbc_->qddot()(act.actuated_v()[k]);
    EXPECT_NEAR(wbc_->command().qd_des(k), qdd * dt, 1e-15);
    EXPECT_NEAR(wbc_->command().q_des(k), q_(act.actuated_q()[k]) + qdd * dt * dt, 1e-15);
  }
}

TEST_F(IhwbcHumanoid, MovingWithTrackingErrors) {
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < rs_->nv(); ++i) v_(i) = 0.2 * u(gen);
  v_(9) = v_(10);  // respect the rolling-knee coupling in the measured state
  v_(16) = v_(17);
  tci_.task("com").set_desired_pos(tci_.task("com").pos() + Eigen::Vector3d(0.02, -0.01, -0.03));
  tick();
  expect_consistent();
}

TEST_F(IhwbcHumanoid, SingleSupportInactiveContact) {
  tci_.contact("r_foot").set_active(false);
  tci_.task("com").set_desired_pos(tci_.task("com").pos() + Eigen::Vector3d(0.0, 0.05, 0.0));
  tick();
  expect_consistent();
  const Eigen::VectorXd& F = wbc_->reaction_forces();
  EXPECT_LT(F.segment<6>(6).norm(), 1e-9);  // no force on the lifted foot
}

TEST_F(IhwbcHumanoid, RampedToZeroMaxNormalForce) {
  // The max-normal-force ramp ends at exactly 0 on an ACTIVE contact: the cone
  // degenerates to F = 0 (0 <= Fz <= 0), a degenerate vertex for the QP.
  for (const double fz_max : {50.0, 1.0, 0.0}) {
    tci_.contact("r_foot").set_max_normal_force(fz_max);
    tick();
    expect_consistent();
    EXPECT_LE(wbc_->reaction_forces()(8), fz_max + 1e-9);
  }
  EXPECT_LT(wbc_->reaction_forces().segment<6>(6).norm(), 1e-9);
}

TEST_F(IhwbcHumanoid, TorqueLimitsRespected) {
  IhwbcConfig cfg;
  cfg.torque_limits = true;
  Ihwbc limited(*rs_, tci_, cfg);
  // Violent joint accelerations: beyond what the motors can produce.
  Task& joint = tci_.task("joint");
  joint.set_desired_acc(Eigen::VectorXd::Constant(joint.dim(), 400.0));
  joint.set_weight(100.0);
  rs_->update(q_, v_);
  tci_.update_all(*rs_, q_, v_);
  ASSERT_TRUE(limited.solve(*rs_, tci_, q_, v_)) << rpc::qp::to_string(limited.status());
  const auto& lim = limited.actuation().effort_limits();
  // Without limits the same command exceeds some effort limit (the rows are binding).
  ASSERT_TRUE(wbc_->solve(*rs_, tci_, q_, v_));
  double worst = 0.0;
  for (int k = 0; k < wbc_->actuation().num_actuated(); ++k) {
    worst = std::max(worst, std::abs(wbc_->torques()(k)) / lim[k]);
  }
  EXPECT_GT(worst, 1.0);
  for (int k = 0; k < limited.actuation().num_actuated(); ++k) {
    EXPECT_LE(std::abs(limited.torques()(k)), lim[k] * (1.0 + 1e-9));
  }
  const Eigen::VectorXd r = test::dynamics_residual(*rs_, tci_, limited.actuation(),
                                                    limited.qddot(), limited.reaction_forces(),
                                                    limited.internal_forces(), limited.torques());
  EXPECT_LT(r.cwiseAbs().maxCoeff(), 1e-8);
}

TEST(IhwbcArm, LinkPosTaskAccelerationIsProduced) {
  auto rs = test::load_robot("arm", false);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(rs->nq());
  q << 0.1, -0.3, 0.2, -1.5, 0.1, 1.2, 0.3, 0.02;
  Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(rs->nv(), -0.5, 0.5);
  TCIContainer tci;
  auto& ee = tci.emplace_task<LinkPosTask>(*rs, "ee_pos", "ee");
  ee.set_kp(100.0);
  ee.set_kd(20.0);
  const double w = 1.0;
  ee.set_weight(w);
  IhwbcConfig cfg;
  Ihwbc wbc(*rs, tci, cfg);
  rs->update(q, v);
  tci.update_all(*rs, q, v);
  ee.set_desired_pos(ee.pos() + Eigen::Vector3d(0.05, -0.02, 0.03));
  tci.update_all(*rs, q, v);
  ASSERT_TRUE(wbc.solve(*rs, tci, q, v));
  // The torques, through the forward dynamics, produce the commanded EE acceleration.
  const Eigen::VectorXd qdd =
      rs->mass_matrix().ldlt().solve(wbc.torques() - rs->nonlinear_effects());
  const Eigen::Vector3d acc = ee.jacobian() * qdd + ee.jdot_v();
  // Regularized least squares: |J qdd - b| <= lambda / (w sigma_min^2) |b| (b = cmd - Jdot v).
  const Eigen::Vector3d b = ee.xddot_cmd() - ee.jdot_v();
  const double smin = Eigen::JacobiSVD<Eigen::MatrixXd>(ee.jacobian()).singularValues().minCoeff();
  const double bound = cfg.lambda_qddot / (w * smin * smin) * b.norm() + 1e-9;
  EXPECT_LT((acc - ee.xddot_cmd()).norm(), bound)
      << acc.transpose() << " vs " << ee.xddot_cmd().transpose();
  EXPECT_LT((qdd - wbc.qddot()).norm(), 1e-8 * (1 + qdd.norm()));
}

}  // namespace
}  // namespace rpc::wbc

namespace rpc::wbc {
namespace {

// The condensed QP over F (default) and the full QP over [qddot; F] (taken with
// torque limits) have the same optimum when no limit is active: compare both
// on a moving humanoid state with one foot lifted off (an inactive contact).
TEST(IhwbcCondensed, SameOptimumAsTheFullQp) {
  auto rs = test::load_robot("humanoid", true);
  Eigen::VectorXd q = test::humanoid_standing_q(*rs);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd v = Eigen::VectorXd::NullaryExpr(rs->nv(), [&] { return 0.3 * u(rng); });
  TCIContainer tci;
  test::build_humanoid_tci(*rs, tci);
  test::hold_current(tci, *rs, q, v);
  IhwbcConfig full_cfg;
  full_cfg.torque_limits = true;
  Ihwbc condensed(*rs, tci), full(*rs, tci, full_cfg);
  for (int k = 0; k < 3; ++k) {
    if (k == 2) tci.contact("r_foot").set_active(false);
    for (int i = 7; i < q.size(); ++i) q(i) += 0.01 * u(rng);
    rs->update(q, v);
    tci.update_all(*rs, q, v);
    ASSERT_TRUE(condensed.solve(*rs, tci, q, v));
    ASSERT_TRUE(full.solve(*rs, tci, q, v));
    // no torque limit active in the full QP (else the optima may differ)
    ASSERT_LT((full.torques().cwiseAbs().array() /
               Eigen::Map<const Eigen::ArrayXd>(full.actuation().effort_limits().data(),
                                                 full.actuation().num_actuated()))
                  .maxCoeff(),
              1.0);
    EXPECT_LT((condensed.qddot() - full.qddot()).cwiseAbs().maxCoeff(),
              1e-7 * std::max(1.0, full.qddot().cwiseAbs().maxCoeff()));
    EXPECT_LT((condensed.reaction_forces() - full.reaction_forces()).cwiseAbs().maxCoeff(),
              1e-7 * std::max(1.0, full.reaction_forces().cwiseAbs().maxCoeff()));
    EXPECT_LT((condensed.torques() - full.torques()).cwiseAbs().maxCoeff(), 1e-6);
  }
}

}  // namespace
}  // namespace rpc::wbc
