// End-to-end helpers for the MPC locomotion tests: run a launch of tests/mpc_e2e/launch
// (rpc::test::run_launch, tests/common/launch_log.hpp) and measure the base.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "../common/launch_log.hpp"

namespace rpc::test {

using MpcLog = LaunchLog;

inline MpcLog run_mpc_launch(const std::string& launch, int salt, double timeout_s,
                             LaunchMode mode = LaunchMode::kMultiProcess) {
  return run_launch(std::string(RPC_SOURCE_DIR) + "/tests/mpc_e2e/launch", launch, salt, timeout_s, mode);
}

/// Mean heading-frame CoM velocity (x, y) and mean yaw rate over [t0, t1] (ground truth).
struct MeanVelocity {
  double vx = 0.0, vy = 0.0, yaw_rate = 0.0;
  double min_base_z = 1e9, max_tilt = 0.0;
  int samples = 0;
};

inline MeanVelocity mean_velocity(const MpcLog& r, double t0, double t1) {
  MeanVelocity m;
  double yaw_prev = 0.0, yaw_sum = 0.0, t_first = -1.0, t_last = 0.0;
  for (const auto& g : r.truth) {
    const double t = seconds(g.utime);
    if (t < t0 || t > t1) continue;
    const double yaw = yaw_of(g.base_quat);
    if (t_first < 0.0) {
      t_first = t;
    } else {
      yaw_sum += std::remainder(yaw - yaw_prev, 2.0 * M_PI);
    }
    yaw_prev = yaw;
    t_last = t;
    const double c = std::cos(yaw), s = std::sin(yaw);
    m.vx += c * g.com_vel[0] + s * g.com_vel[1];
    m.vy += -s * g.com_vel[0] + c * g.com_vel[1];
    m.min_base_z = std::min(m.min_base_z, g.base_pos[2]);
    const Eigen::Quaterniond Q(g.base_quat[0], g.base_quat[1], g.base_quat[2], g.base_quat[3]);
    const Eigen::Vector3d z = Q * Eigen::Vector3d::UnitZ();
    m.max_tilt = std::max(m.max_tilt, std::acos(std::min(1.0, z.z())));
    ++m.samples;
  }
  if (m.samples > 0) {
    m.vx /= m.samples;
    m.vy /= m.samples;
  }
  if (t_last > t_first) m.yaw_rate = yaw_sum / (t_last - t_first);
  return m;
}

}  // namespace rpc::test
