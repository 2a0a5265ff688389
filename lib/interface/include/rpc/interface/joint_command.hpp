// JointCommand: the controller's command to the joints for one servo tick (the paper's
// Interface "Command"; on the wire: JOINT_COMMAND, rpc::joint_command_t). The bridge applies the
// joint impedance  tau = tau_ff + kp (q_des - q) + kd (qd_des - qd)  per joint (rpc::model order,
// every joint; passive joints get zeros), or joint damping when `damping` asks for it.
// utime / seq are those of the SENSORS tick the command answers.
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace rpc::interface {

struct JointCommand {
  int64_t utime = 0;
  int64_t seq = 0;
  Eigen::VectorXd q_des, qd_des, kp, kd, tau_ff;
  bool damping = false;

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
