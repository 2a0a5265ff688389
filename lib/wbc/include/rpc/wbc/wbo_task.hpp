// WBOTask: whole-body orientation, i.e. the orientation of the average
// centroidal rigid body (Chen et al. 2023, "Integrable whole-body orientation
// coordinates for legged robots"). Implementation choice:
//   velocity: the average angular velocity  w_avg = I_c^{-1} k_G = J v with
//             J = I_c^{-1} A_g[angular rows]   (3 x nv, world axes),
//             I_c = rotational composite inertia about the CoM (Data::I_g).
//   bias:     Jdot_v = I_c^{-1} (Adot_g v [angular] - dI_c/dt w_avg).
//   position: the (non-integrable) average orientation is replaced by a proxy
//             frame that moves with the trunk (e.g. "torso" or the base link):
//             pos = quaternion (w,x,y,z) of R_W,proxy, pos_err = log(R_des R^T)
//             (world frame). This is exact for the velocity / acceleration
//             levels and a first-order proxy for the orientation level.
// The proxy frame must be tracked. Default name "wbo".
#pragma once

#include <string>

#include "rpc/wbc/task.hpp"

namespace rpc::wbc {

class WBOTask : public Task {
 public:
  WBOTask(const RobotSystem& robot, const std::string& proxy_frame, std::string name = "wbo");

 protected:
  void compute(const RobotSystem& robot, const VecRef& q, const VecRef& v) override;

 private:
  int frame_;
};

}  // namespace rpc::wbc
