// Exponential / logarithm maps between rotation vectors and unit quaternions.
//   quat_exp(v): rotation of angle |v| (rad) about v / |v|.
//   quat_log(q): the rotation vector of q with angle in [0, pi] (q and -q give the same).
// Allocation-free, valid for all inputs (small-angle branches use the Taylor limits).
#pragma once

#include <Eigen/Geometry>
#include <cmath>

namespace rpc::interp {

inline Eigen::Quaterniond quat_exp(const Eigen::Vector3d& v) {
  const double angle = v.norm();
  if (angle < 1e-12) {
    Eigen::Quaterniond q(1.0, 0.5 * v.x(), 0.5 * v.y(), 0.5 * v.z());
    return q.normalized();
  }
  const Eigen::Vector3d xyz = (std::sin(0.5 * angle) / angle) * v;
  return Eigen::Quaterniond(std::cos(0.5 * angle), xyz.x(), xyz.y(), xyz.z());
}

inline Eigen::Vector3d quat_log(const Eigen::Quaterniond& q_in) {
  Eigen::Quaterniond q = q_in.normalized();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const double vn = q.vec().norm();
  if (vn < 1e-12) return (2.0 / q.w()) * q.vec();
  return (2.0 * std::atan2(vn, q.w()) / vn) * q.vec();
}

}  // namespace rpc::interp
