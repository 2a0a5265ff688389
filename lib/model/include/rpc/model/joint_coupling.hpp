// JointCoupling: a linear holonomic coupling between two 1-DoF joints,
//
//     q_slave = ratio * q_master + offset        (so qd_slave = ratio * qd_master),
//
// i.e. a URDF <mimic joint="master" multiplier="ratio" offset="offset"/> on the
// slave joint, or a rolling-contact knee (proximal = slave, distal = master,
// ratio 1, offset 0). Units: those of the joints (rad or m); a revolute slave of a
// prismatic master has ratio in rad/m and offset in rad.
// The slave stays a degree of freedom of rpc::model (M, nle, Jacobians are those
// of the unconstrained tree); the coupling is imposed by the simulators (MuJoCo
// joint equality, ODE constraint row) and by the whole-body controllers
// (rpc::wbc::CoupledJointConstraint). The slave has no actuator of its own: its
// torque is carried by the master's actuator (see rpc::wbc::InternalForceProjection).
#pragma once

#include <string>
#include <utility>

namespace rpc::model {

struct JointCoupling {
  std::string slave;   ///< joint whose position follows (URDF: the joint carrying <mimic>)
  std::string master;  ///< driving joint
  double ratio = 1.0;  ///< dq_slave / dq_master (URDF multiplier)
  double offset = 0.0;  ///< q_slave at q_master = 0 (URDF offset)

  JointCoupling() = default;
  JointCoupling(std::string slave_joint, std::string master_joint, double ratio_ = 1.0,
                double offset_ = 0.0)
      : slave(std::move(slave_joint)), master(std::move(master_joint)), ratio(ratio_),
        offset(offset_) {}
  bool operator==(const JointCoupling& o) const {
    return slave == o.slave && master == o.master && ratio == o.ratio && offset == o.offset;
  }
};

}  // namespace rpc::model
