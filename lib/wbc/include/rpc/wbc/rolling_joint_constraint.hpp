// RollingJointConstraint: 1:1 coupling of a rolling-contact knee,
//   qdot_proximal - qdot_distal = 0,
// i.e. a CoupledJointConstraint with slave = proximal (passive), master = distal,
// ratio 1 (see coupled_joint_constraint.hpp). One object per coupled pair
// (humanoid: l_knee_proximal / l_knee_distal and r_knee_proximal / r_knee_distal).
// Throws for unknown joints.
#pragma once

#include <string>

#include "rpc/wbc/coupled_joint_constraint.hpp"

namespace rpc::wbc {

class RollingJointConstraint : public CoupledJointConstraint {
 public:
  RollingJointConstraint(const rpc::model::RobotSystem& robot, std::string name,
                         const std::string& proximal_joint, const std::string& distal_joint)
      : CoupledJointConstraint(robot, std::move(name), {proximal_joint, distal_joint, 1.0, 0.0}) {}
  int proximal_v() const { return slave_v(); }
  int distal_v() const { return master_v(); }
};

}  // namespace rpc::wbc
