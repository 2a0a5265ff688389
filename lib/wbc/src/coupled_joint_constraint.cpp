#include "rpc/wbc/coupled_joint_constraint.hpp"

#include "rpc/wbc/tci_container.hpp"

namespace rpc::wbc {

namespace {
int v_index(const rpc::model::RobotSystem& robot, const std::string& joint) {
  return robot.model().joints()[robot.model().joint_index(joint)].idx_v;
}
}  // namespace

CoupledJointConstraint::CoupledJointConstraint(const rpc::model::RobotSystem& robot,
                                               std::string name,
                                               const rpc::model::JointCoupling& coupling)
    : InternalConstraint(std::move(name), 1, robot.nv()),
      slave_v_(v_index(robot, coupling.slave)),
      master_v_(v_index(robot, coupling.master)),
      ratio_(coupling.ratio) {
  J_(0, slave_v_) = 1.0;
  J_(0, master_v_) = -ratio_;
}

void CoupledJointConstraint::update(const rpc::model::RobotSystem& /*robot*/) {
  // Constant Jacobian, zero bias: nothing to do.
}

void add_model_couplings(const rpc::model::RobotSystem& robot, TCIContainer& tci) {
  for (const rpc::model::JointCoupling& c : robot.model().couplings()) {
    const int slave = v_index(robot, c.slave);
    bool present = false;
    for (const auto& ic : tci.internal_constraints()) {
      const auto* cj = dynamic_cast<const CoupledJointConstraint*>(ic.get());
      present = present || (cj != nullptr && cj->slave_v() == slave);
    }
    if (!present) tci.emplace_internal_constraint<CoupledJointConstraint>(robot, c.slave + "_coupling", c);
  }
}

}  // namespace rpc::wbc
