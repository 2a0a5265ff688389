// LinkPosTask: position of a frame origin in the WORLD frame [m].
//   x = p_WF, J = linear rows of the world-aligned frame Jacobian (3 x nv),
//   Jdot_v = linear part of the frame's classical acceleration bias,
//   pos_err = p_des - p_WF, vel = J v.
// The frame must be tracked by the RobotSystem (constructor throws otherwise).
#pragma once

#include <string>

#include "rpc/wbc/task.hpp"

namespace rpc::wbc {

class LinkPosTask : public Task {
 public:
  LinkPosTask(const RobotSystem& robot, std::string name, const std::string& frame);
  int tracked_frame() const { return frame_; }

 protected:
  void compute(const RobotSystem& robot, const VecRef& q, const VecRef& v) override;

 private:
  int frame_;
};

}  // namespace rpc::wbc
