// JointCommand: the output of a WBC tick for the joint impedance of the bridge,
//   tau = tau_ff + kp (q_des - q) + kd (qd_des - qd),
// one entry per ACTUATED joint in model joint order (Actuation::actuated_names()).
// Units: rad (m), rad/s (m/s), N m (N).
#pragma once

#include <Eigen/Core>

namespace rpc::wbc {

struct JointCommand {
  Eigen::VectorXd q_des;
  Eigen::VectorXd qd_des;
  Eigen::VectorXd tau_ff;

  void resize(int n) {
    q_des = Eigen::VectorXd::Zero(n);
    qd_des = Eigen::VectorXd::Zero(n);
    tau_ff = Eigen::VectorXd::Zero(n);
  }
};

}  // namespace rpc::wbc
