// RollingJointConstraint: 1:1 coupling of a rolling-contact knee,
//   qdot_proximal - qdot_distal = 0,
// as a constant 1 x nv Jacobian (+1 at the proximal v index, -1 at the distal one)
// and Jdot_v = 0. One object per coupled pair (humanoid: l_knee_proximal /
// l_knee_distal and r_knee_proximal / r_knee_distal). Throws for unknown joints.
#pragma once

#include <string>

#include "rpc/wbc/internal_constraint.hpp"

namespace rpc::wbc {

class RollingJointConstraint : public InternalConstraint {
 public:
  RollingJointConstraint(const rpc::model::RobotSystem& robot, std::string name,
                         const std::string& proximal_joint, const std::string& distal_joint);
  void update(const rpc::model::RobotSystem& robot) override;
  int proximal_v() const { return prox_v_; }
  int distal_v() const { return dist_v_; }

 private:
  int prox_v_, dist_v_;
};

}  // namespace rpc::wbc
