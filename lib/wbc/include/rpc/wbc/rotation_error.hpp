// Orientation helpers shared by the orientation tasks (fixed-size, allocation-free).
//
// Quaternions are Eigen::Vector4d in (w, x, y, z) order, the order of the base
// quaternion in q (see rpc/model/model.hpp).
// Orientation error convention (LinkOriTask, WBOTask):
//   e_W = log(R_des R^T)  (rotation vector, WORLD frame, |e| <= pi)
// i.e. the world-frame rotation that takes the current orientation R = R_WF onto
// R_des. Computed through the quaternion q_err = q_des * q^-1 with w >= 0 (shortest
// rotation): e = 2 atan2(|v|, w) v / |v|. For small errors e ~ 2 v.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace rpc::wbc {

/// (w, x, y, z) vector -> normalized Eigen quaternion.
inline Eigen::Quaterniond quat_from_wxyz(const Eigen::Vector4d& q_wxyz) {
  Eigen::Quaterniond q(q_wxyz(0), q_wxyz(1), q_wxyz(2), q_wxyz(3));
  q.normalize();
  return q;
}

/// Eigen quaternion -> (w, x, y, z) vector.
inline Eigen::Vector4d wxyz_from_quat(const Eigen::Quaterniond& q) {
  return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
}

/// Rotation vector of the unit quaternion q (shortest rotation, |result| <= pi).
inline Eigen::Vector3d quat_log(const Eigen::Quaterniond& q) {
  const double sign = q.w() < 0.0 ? -1.0 : 1.0;
  const Eigen::Vector3d v = sign * q.vec();
  const double w = sign * q.w();
  const double s = v.norm();
  if (s < 1e-12) return 2.0 * v;  // first-order; exact to O(s^3)
  return (2.0 * std::atan2(s, w) / s) * v;
}

/// e_W = log(R_des R^T) from quaternions (both world-from-frame).
inline Eigen::Vector3d orientation_error_W(const Eigen::Quaterniond& q_des,
                                           const Eigen::Quaterniond& q) {
  return quat_log(q_des * q.conjugate());
}

}  // namespace rpc::wbc
