// CAMTask: centroidal angular momentum k_G (about the CoM, world axes) [N m s].
//   J = angular rows of A_g (3 x nv), Jdot_v = angular part of Adot_g v,
//   vel = k_G = J v, no position (pos_dim 0, pos_err = 0, kp unused).
//   Command (a rate of momentum, N m):  kdot_cmd = kdot_des + kd .* (k_des - k_G),
//   with k_des set through set_desired_vel() and kdot_des through set_desired_acc();
//   the default k_des = 0 damps the angular momentum.
// Default name "cam".
#pragma once

#include <string>

#include "rpc/wbc/task.hpp"

namespace rpc::wbc {

class CAMTask : public Task {
 public:
  explicit CAMTask(const RobotSystem& robot, std::string name = "cam");

 protected:
  void compute(const RobotSystem& robot, const VecRef& q, const VecRef& v) override;
};

}  // namespace rpc::wbc
