// JointTargets: the joint impedance a device applies for one servo tick (what the bridge policy
// decided, or what emulated motors were told):
//   tau = tau_ff + kp (q_des - q) + kd (qd_des - qd)      per joint, rpc::model order,
// clamped by the device to each joint's effort limit (a passive joint: 0).
#pragma once

#include <Eigen/Core>

namespace rpc::interface {

struct JointTargets {
  Eigen::VectorXd q_des, qd_des, kp, kd, tau_ff;
  void resize(int n) {
    q_des.setZero(n);
    qd_des.setZero(n);
    kp.setZero(n);
    kd.setZero(n);
    tau_ff.setZero(n);
  }
  int num_joints() const { return static_cast<int>(q_des.size()); }
};

}  // namespace rpc::interface
