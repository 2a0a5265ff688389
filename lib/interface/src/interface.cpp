#include <cmath>

#include "rpc/interface/bridge_mode.hpp"
#include "rpc/interface/robot_state.hpp"

namespace rpc::interface {

const char* to_string(BridgeMode m) {
  switch (m) {
    case BridgeMode::kNormal: return "normal";
    case BridgeMode::kDamping: return "damping";
    case BridgeMode::kEstop: return "e-stop";
    case BridgeMode::kFixture: return "fixture";
    case BridgeMode::kFault: return "fault";
    case BridgeMode::kHold: return "hold";
  }
  return "?";
}

bool valid_bridge_mode(int8_t v) { return v >= 0 && v <= static_cast<int8_t>(BridgeMode::kHold); }

bool RobotState::to_generalized(bool floating_base, Eigen::VectorXd& q_out, Eigen::VectorXd& v_out) const {
  const int nj = num_joints();
  int off_q = 0, off_v = 0;
  if (floating_base) {
    if (!(std::abs(base_quat_WB.norm() - 1.0) < 1e-3)) return false;
    const Eigen::Quaterniond quat = base_quat_WB.normalized();
    q_out.head<3>() = base_pos_W;
    q_out.segment<4>(3) << quat.w(), quat.x(), quat.y(), quat.z();
    v_out.head<3>() = base_lin_vel_W;
    v_out.segment<3>(3) = quat.toRotationMatrix().transpose() * base_ang_vel_W;
    off_q = 7;
    off_v = 6;
  }
  q_out.segment(off_q, nj) = q;
  v_out.segment(off_v, nj) = qd;
  return q_out.allFinite() && v_out.allFinite();
}

}  // namespace rpc::interface
