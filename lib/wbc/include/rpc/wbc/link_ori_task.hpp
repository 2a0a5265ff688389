// LinkOriTask: orientation of a frame in the WORLD frame.
//   desired / current position: quaternion (w, x, y, z) of R_WF (pos_dim 4),
//   pos_err = log(R_des R_WF^T) (rotation vector, world frame, rad; see
//   rotation_error.hpp), J = angular rows of the world-aligned frame Jacobian
//   (3 x nv), vel = w_WF (world, rad/s), Jdot_v = angular bias (rad/s^2).
// The desired quaternion defaults to identity. The frame must be tracked.
#pragma once

#include <string>

#include "rpc/wbc/task.hpp"

namespace rpc::wbc {

class LinkOriTask : public Task {
 public:
  LinkOriTask(const RobotSystem& robot, std::string name, const std::string& frame);
  int tracked_frame() const { return frame_; }

 protected:
  void compute(const RobotSystem& robot, const VecRef& q, const VecRef& v) override;

 private:
  int frame_;
};

}  // namespace rpc::wbc
