// Heading helpers for flat-ground walking (rotations about world z only).
// Angles in radians; yaw is the rotation about world z of a body's x axis.
#pragma once

#include <Eigen/Geometry>
#include <cmath>

namespace rpc::planning {

/// Wraps an angle to (-pi, pi].
inline double wrap_angle(double a) {
  a = std::fmod(a + M_PI, 2.0 * M_PI);
  if (a <= 0.0) a += 2.0 * M_PI;
  return a - M_PI;
}

/// Yaw of the body x axis projected on the ground plane.
inline double yaw_of(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d x = q * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

/// Pure-yaw rotation.
inline Eigen::Quaterniond yaw_quaternion(double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
}

/// Mid-angle of two headings along the short arc: a + wrap(b - a) / 2.
inline double mean_yaw(double a, double b) { return wrap_angle(a + 0.5 * wrap_angle(b - a)); }

}  // namespace rpc::planning
