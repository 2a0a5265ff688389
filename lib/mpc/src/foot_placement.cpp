#include "rpc/mpc/foot_placement.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rpc::mpc {

void FootPlacementConfig::validate() const {
  const auto fail = [](const std::string& what) {
    throw std::invalid_argument("FootPlacementConfig." + what);
  };
  if (!(height > 0.0)) fail("height must be > 0");
  if (!(gravity > 0.0)) fail("gravity must be > 0");
  if (!(max_reach > 0.0)) fail("max_reach must be > 0");
  if (!std::isfinite(k_velocity) || !std::isfinite(k_capture) || !std::isfinite(k_centrifugal)) {
    fail("gains must be finite");
  }
}

Eigen::Vector3d raibert_foothold(const FootPlacementConfig& config, const Eigen::Vector3d& hip_W,
                                 const Eigen::Vector3d& v_W, const Eigen::Vector3d& v_des_W,
                                 double yaw_rate_des, double t_stance, double ground_z) {
  const double tc = std::sqrt(config.height / config.gravity);
  const Eigen::Vector2d v = v_W.head<2>(), dv = v - v_des_W.head<2>();
  const Eigen::Vector2d v_cross_w(v.y() * yaw_rate_des, -v.x() * yaw_rate_des);
  Eigen::Vector2d offset = 0.5 * t_stance * v + (config.k_velocity + config.k_capture * tc) * dv +
                           config.k_centrifugal * tc * v_cross_w;
  const double r = offset.norm();
  if (r > config.max_reach) offset *= config.max_reach / r;
  return Eigen::Vector3d(hip_W.x() + offset.x(), hip_W.y() + offset.y(), ground_z);
}

Eigen::Vector3d capture_point_foothold(const FootPlacementConfig& config, const Eigen::Vector2d& com_td,
                                       const Eigen::Vector2d& vel_td, const Eigen::Vector2d& offset_W,
                                       const Eigen::Vector2d& v_des_W, double t_step, double ground_z,
                                       double yaw_rate_des) {
  const double w = std::sqrt(config.gravity / config.height), T = std::max(t_step, 1e-3);
  const double E = std::exp(w * T);
  const Eigen::Vector2d hip = com_td + offset_W;
  const Eigen::Vector2d centripetal(v_des_W.y() * yaw_rate_des, -v_des_W.x() * yaw_rate_des);  // v_des x omega
  Eigen::Vector2d d = vel_td / w - (T / (E - 1.0)) * v_des_W + centripetal / (w * w);  // p - hip
  const double r = d.norm();
  if (r > config.max_reach) d *= config.max_reach / r;
  return Eigen::Vector3d(hip.x() + d.x(), hip.y() + d.y(), ground_z);
}

}  // namespace rpc::mpc
