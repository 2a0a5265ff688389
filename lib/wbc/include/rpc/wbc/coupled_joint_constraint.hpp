// CoupledJointConstraint: the internal constraint of a joint coupling
// q_slave = ratio * q_master + offset (rpc::model::JointCoupling: a URDF <mimic>
// or a rolling-contact knee), at the velocity/acceleration level:
//   qdot_slave - ratio * qdot_master = 0,   J_int = e_slave' - ratio e_master' (1 x nv),
//   Jdot_int v = 0 (constant Jacobian).
// The slave must be passive (URDF effort 0, or a coupling slave of the model, see
// Actuation); InternalForceProjection then gives it zero torque and the master's
// motor carries tau_master + ratio * tau_slave.
// add_model_couplings() adds one per coupling of the model (the URDF's <mimic>s).
// Throws std::runtime_error for unknown joints. Real-time safety: update() does
// nothing (the Jacobian is constant).
#pragma once

#include <string>

#include "rpc/model/joint_coupling.hpp"
#include "rpc/wbc/internal_constraint.hpp"

namespace rpc::wbc {

class TCIContainer;

class CoupledJointConstraint : public InternalConstraint {
 public:
  CoupledJointConstraint(const rpc::model::RobotSystem& robot, std::string name,
                         const rpc::model::JointCoupling& coupling);
  void update(const rpc::model::RobotSystem& robot) override;
  int slave_v() const { return slave_v_; }
  int master_v() const { return master_v_; }
  double ratio() const { return ratio_; }

 private:
  int slave_v_, master_v_;
  double ratio_;
};

/// Adds a CoupledJointConstraint named "<slave>_coupling" for every coupling of
/// robot.model() (URDF <mimic>) that `tci` does not constrain yet.
void add_model_couplings(const rpc::model::RobotSystem& robot, TCIContainer& tci);

}  // namespace rpc::wbc
