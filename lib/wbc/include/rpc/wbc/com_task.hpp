// CoMTask: centre of mass position in the WORLD frame [m].
//   x = com_W, J = J_com (3 x nv), Jdot_v = (Adot_g v)_linear / m
//   (centroidal_bias.hpp), pos_err = com_des - com_W, vel = J v.
// Axes::kXY keeps only the x and y rows (dim 2, e.g. when the height is
// controlled by a base task). Default name "com".
#pragma once

#include <string>

#include "rpc/wbc/task.hpp"

namespace rpc::wbc {

class CoMTask : public Task {
 public:
  enum class Axes { kXYZ, kXY };
  explicit CoMTask(const RobotSystem& robot, std::string name = "com", Axes axes = Axes::kXYZ);

 protected:
  void compute(const RobotSystem& robot, const VecRef& q, const VecRef& v) override;
};

}  // namespace rpc::wbc
