#include "rpc/wbc/rolling_joint_constraint.hpp"

namespace rpc::wbc {

RollingJointConstraint::RollingJointConstraint(const rpc::model::RobotSystem& robot,
                                               std::string name, const std::string& proximal_joint,
                                               const std::string& distal_joint)
    : InternalConstraint(std::move(name), 1, robot.nv()),
      prox_v_(robot.model().joints()[robot.model().joint_index(proximal_joint)].idx_v),
      dist_v_(robot.model().joints()[robot.model().joint_index(distal_joint)].idx_v) {
  J_(0, prox_v_) = 1.0;
  J_(0, dist_v_) = -1.0;
}

void RollingJointConstraint::update(const rpc::model::RobotSystem& /*robot*/) {
  // Constant Jacobian, zero bias: nothing to do.
}

}  // namespace rpc::wbc
