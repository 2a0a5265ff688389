// WBIC: physical consistency and strict priority on the quadruped, the humanoid
// (rolling knees) and the fixed-base arm. Tolerances as in test_ihwbc.cpp.
#include <gtest/gtest.h>

#include <random>

#include "rpc/wbc/wbic.hpp"
#include "wbc_checks.hpp"
#include "wbc_fixtures.hpp"

namespace rpc::wbc {
namespace {

struct WbicRig {
  std::unique_ptr<rpc::model::RobotSystem> rs;
  Eigen::VectorXd q, v;
  TCIContainer tci;
  std::unique_ptr<Wbic> wbc;

  void tick() {
    rs->update(q, v);
    tci.update_all(*rs, q, v);
    ASSERT_TRUE(wbc->solve(*rs, tci, q, v)) << rpc::qp::to_string(wbc->status());
  }
  void expect_consistent() const {
    const Eigen::VectorXd r =
        test::dynamics_residual(*rs, tci, wbc->actuation(), wbc->qddot(), wbc->reaction_forces(),
                                wbc->internal_forces(), wbc->torques());
    EXPECT_LT(r.cwiseAbs().maxCoeff(), 1e-8) << r.transpose();
    EXPECT_GE(test::min_cone_margin(tci, wbc->reaction_forces()),
              -1e-9 * wbc->reaction_forces().norm());
    // Active contacts and internal constraints: zero acceleration in qddot_cmd.
    int f = 0;
    for (const auto& c : tci.contacts()) {
      if (c->active()) {
        EXPECT_LT((c->jacobian() * wbc->qddot_cmd() + c->jdot_v()).norm(), 1e-8) << c->name();
        EXPECT_LT((c->jacobian() * wbc->delta_q()).norm(), 1e-9) << c->name();
      } else {
        EXPECT_LT(wbc->reaction_forces().segment(f, c->dim()).norm(), 1e-9) << c->name();
      }
      f += c->dim();
    }
    for (const auto& c : tci.internal_constraints()) {
      EXPECT_LT((c->jacobian() * wbc->qddot() + c->jdot_v()).norm(), 1e-9);
    }
  }
};

WbicRig quadruped_rig() {
  WbicRig rig;
  rig.rs = test::load_robot("quadruped", true);
  rig.q = test::quadruped_standing_q(*rig.rs);
  rig.v = Eigen::VectorXd::Zero(rig.rs->nv());
  test::build_quadruped_tci(*rig.rs, rig.tci);
  rig.rs->update(rig.q, rig.v);
  test::hold_current(rig.tci, *rig.rs, rig.q, rig.v);
  rig.wbc = std::make_unique<Wbic>(*rig.rs, rig.tci);
  return rig;
}

WbicRig humanoid_rig() {
  WbicRig rig;
  rig.rs = test::load_robot("humanoid", true);
  rig.q = test::humanoid_standing_q(*rig.rs);
  rig.v = Eigen::VectorXd::Zero(rig.rs->nv());
  test::build_humanoid_tci(*rig.rs, rig.tci);
  rig.rs->update(rig.q, rig.v);
  test::hold_current(rig.tci, *rig.rs, rig.q, rig.v);
  rig.wbc = std::make_unique<Wbic>(*rig.rs, rig.tci);
  return rig;
}

TEST(WbicQuadruped, StandingOnFourFeet) {
  WbicRig rig = quadruped_rig();
  rig.tick();
  rig.expect_consistent();
  const double m = rig.rs->data().mass, g = 9.81;
  EXPECT_NEAR(test::total_vertical_force(rig.tci, rig.wbc->reaction_forces()), m * g, 0.01 * m * g);
  EXPECT_LT(rig.wbc->qddot().norm(), 1e-3);  // at rest, nothing commanded
  EXPECT_LT(rig.wbc->delta_f().norm(), 1e-2);
  EXPECT_EQ(rig.wbc->command().tau_ff.size(), 12);
}

TEST(WbicQuadruped, StrictPriorityWithErrors) {
  WbicRig rig = quadruped_rig();
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < rig.rs->nv(); ++i) rig.v(i) = 0.3 * u(gen);
  rig.tci.task("com").set_desired_pos(rig.tci.task("com").pos() +
                                      Eigen::Vector3d(0.02, 0.01, -0.02));
  rig.tick();
  rig.expect_consistent();
  // CoM (priority 1) and body orientation (2) use the 6 free dofs and are met
  // exactly by qddot_cmd, and their position errors by delta_q.
  for (const std::string name : {"com", "body_ori"}) {
    const Task& t = rig.tci.task(name);
    EXPECT_LT((t.jacobian() * rig.wbc->qddot_cmd() + t.jdot_v() - t.xddot_cmd()).norm(),
              1e-8 * (1.0 + t.xddot_cmd().norm()))
        << name;
    EXPECT_LT((t.jacobian() * rig.wbc->delta_q() - t.pos_err()).norm(), 1e-9) << name;
  }
  // Newton: linear momentum rate = sum of forces + m g.
  const double m = rig.rs->data().mass;
  const Eigen::Vector3d com_acc =
      rig.rs->com_jacobian() * rig.wbc->qddot() + rig.tci.task("com").jdot_v();
  EXPECT_NEAR(test::total_vertical_force(rig.tci, rig.wbc->reaction_forces()),
              m * (com_acc.z() + 9.81), 1e-6 * m * 9.81);
}

TEST(WbicHumanoid, DoubleSupportWithRollingKnees) {
  WbicRig rig = humanoid_rig();
  rig.tick();
  rig.expect_consistent();
  const double m = rig.rs->data().mass, g = 9.81;
  EXPECT_NEAR(test::total_vertical_force(rig.tci, rig.wbc->reaction_forces()), m * g, 0.01 * m * g);
  EXPECT_EQ(rig.wbc->internal_forces().size(), 2);
  // The coupled pair moves together at the position level too.
  const auto* c = rig.tci.internal_constraints()[0].get();
  EXPECT_LT((c->jacobian() * rig.wbc->delta_q()).norm(), 1e-9);
}

TEST(WbicHumanoid, SingleSupport) {
  WbicRig rig = humanoid_rig();
  rig.tci.contact("r_foot").set_active(false);
  rig.tci.task("r_foot_pos")
      .set_desired_pos(rig.tci.task("r_foot_pos").pos() + Eigen::Vector3d(0, 0, 0.05));
  rig.tick();
  rig.expect_consistent();
}

TEST(WbicHumanoid, RampedToZeroMaxNormalForce) {
  WbicRig rig = humanoid_rig();
  for (const double fz_max : {50.0, 1.0, 0.0}) {
    rig.tci.contact("r_foot").set_max_normal_force(fz_max);
    rig.tick();
    rig.expect_consistent();
    EXPECT_LE(rig.wbc->reaction_forces()(8), fz_max + 1e-9);
  }
  EXPECT_LT(rig.wbc->reaction_forces().segment<6>(6).norm(), 1e-9);
}

TEST(WbicArm, LinkPosTaskAccelerationIsProduced) {
  auto rs = test::load_robot("arm", false);
  Eigen::VectorXd q(rs->nq());
  q << 0.1, -0.3, 0.2, -1.5, 0.1, 1.2, 0.3, 0.02;
  Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(rs->nv(), -0.5, 0.5);
  TCIContainer tci;
  auto& ee = tci.emplace_task<LinkPosTask>(*rs, "ee_pos", "ee");
  ee.set_kp(100.0);
  ee.set_kd(20.0);
  Wbic wbc(*rs, tci);
  rs->update(q, v);
  tci.update_all(*rs, q, v);
  ee.set_desired_pos(ee.pos() + Eigen::Vector3d(0.05, -0.02, 0.03));
  tci.update_all(*rs, q, v);
  ASSERT_TRUE(wbc.solve(*rs, tci, q, v));
  const Eigen::VectorXd qdd =
      rs->mass_matrix().ldlt().solve(wbc.torques() - rs->nonlinear_effects());
  const Eigen::Vector3d acc = ee.jacobian() * qdd + ee.jdot_v();
  EXPECT_LT((acc - ee.xddot_cmd()).norm(), 1e-8 * (1.0 + ee.xddot_cmd().norm()));
  EXPECT_LT((ee.jacobian() * wbc.delta_q() - ee.pos_err()).norm(), 1e-10);
}

}  // namespace
}  // namespace rpc::wbc
