// CoupledJointConstraint on the mimic gripper (URDF <mimic>, ratios -1 and 0.5):
// add_model_couplings adds one per coupling, the slaves are passive, and both
// WBCs return qddot with qdd_slave = ratio qdd_master and zero slave torque
// (the master's motor carries tau_master + ratio tau_slave).
#include <gtest/gtest.h>

#include "rpc/wbc/coupled_joint_constraint.hpp"
#include "rpc/wbc/ihwbc.hpp"
#include "rpc/wbc/joint_task.hpp"
#include "rpc/wbc/link_pos_task.hpp"
#include "rpc/wbc/wbic.hpp"
#include "wbc_checks.hpp"

namespace rpc::wbc {
namespace {

TEST(CoupledJoint, MimicGripperInBothWbcs) {
  auto rs = std::make_unique<rpc::model::RobotSystem>(rpc::model::Model::from_urdf(
      std::string(RPC_SOURCE_DIR) + "/tests/model/urdf/mimic_gripper.urdf",
      rpc::model::BaseType::kFixed));
  const auto& model = rs->model();
  ASSERT_EQ(model.couplings().size(), 2u);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(rs->nq()), v = Eigen::VectorXd::Zero(rs->nv());
  for (const auto& c : model.couplings()) {
    q[model.joints()[model.joint_index(c.slave)].idx_q] =
        c.ratio * q[model.joints()[model.joint_index(c.master)].idx_q] + c.offset;
  }
  TCIContainer tci;
  auto& tip = tci.emplace_task<LinkPosTask>(*rs, "tip", "left_tip");
  tip.set_kp(100.0);
  tip.set_weight(10.0);
  auto& joint = tci.emplace_task<JointTask>(*rs, "joint");
  joint.set_kp(10.0);
  add_model_couplings(*rs, tci);
  add_model_couplings(*rs, tci);  // idempotent
  ASSERT_EQ(tci.internal_constraints().size(), 2u);
  rs->update(q, v);
  tci.update_all(*rs, q, v);
  tip.set_desired_pos(tip.pos() + Eigen::Vector3d(0.01, 0.0, -0.005));
  tci.update_all(*rs, q, v);
  Ihwbc ihwbc(*rs, tci);
  Wbic wbic(*rs, tci);
  ASSERT_EQ(ihwbc.actuation().num_passive(), 2);
  ASSERT_TRUE(ihwbc.solve(*rs, tci, q, v));
  ASSERT_TRUE(wbic.solve(*rs, tci, q, v));
  for (const Eigen::VectorXd* qdd : {&ihwbc.qddot(), &wbic.qddot()}) {
    for (const auto& c : model.couplings()) {
      const int s = model.joints()[model.joint_index(c.slave)].idx_v;
      const int m = model.joints()[model.joint_index(c.master)].idx_v;
      EXPECT_NEAR((*qdd)[s], c.ratio * (*qdd)[m], 1e-9 * (1.0 + std::abs((*qdd)[m])));
    }
    EXPECT_GT(qdd->norm(), 1e-3);  // the tip task moves the gripper
  }
  // Dynamics with the internal force: M qdd + nle = S_a' tau_a + J_int' lambda.
  const Eigen::VectorXd r = test::dynamics_residual(*rs, tci, ihwbc.actuation(), ihwbc.qddot(),
                                                    ihwbc.reaction_forces(),
                                                    ihwbc.internal_forces(), ihwbc.torques());
  EXPECT_LT(r.cwiseAbs().maxCoeff(), 1e-9);
}

}  // namespace
}  // namespace rpc::wbc
