#include "rpc/mpc/srbd.hpp"

#include <cmath>

namespace rpc::mpc {

Eigen::Matrix3d rotation_z(double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  Eigen::Matrix3d R;
  R << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return R;
}

Eigen::Matrix3d skew(const Eigen::Vector3d& r) {
  Eigen::Matrix3d S;
  S << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
  return S;
}

Eigen::Matrix3d rotation_from_rpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d rpy_from_rotation(const Eigen::Matrix3d& R) {
  const double pitch = std::asin(std::max(-1.0, std::min(1.0, -R(2, 0))));
  return Eigen::Vector3d(std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0)));
}

void rotational_step(double dt, double yaw_k, const Eigen::Matrix3d& I_k,
                     const Eigen::Matrix3d& I_next, RotationalStep& out) {
  rotational_step(dt, yaw_k, I_k, I_k.llt().solve(Eigen::Matrix3d::Identity()),
                  I_next.llt().solve(Eigen::Matrix3d::Identity()), out);
}

void rotational_step(double dt, double yaw_k, const Eigen::Matrix3d& I_k,
                     const Eigen::Matrix3d& Ik_inv, const Eigen::Matrix3d& In_inv,
                     RotationalStep& out) {
  const Eigen::Matrix3d E = rotation_z(yaw_k).transpose();
  out.A.setIdentity();
  out.A.block<3, 3>(0, 3) = dt * E;
  out.A.block<3, 3>(3, 3).noalias() = In_inv * I_k;
  out.B.topRows<3>().noalias() = (0.5 * dt * dt) * E * Ik_inv;
  out.B.bottomRows<3>() = dt * In_inv;
}

void dense_step(double dt, double mass, const Eigen::Vector3d& gravity_W, double yaw_k,
                const Eigen::Matrix3d& I_k, const Eigen::Matrix3d& I_next, DenseStep& out) {
  RotationalStep rot;
  rotational_step(dt, yaw_k, I_k, I_next, rot);
  const int r[2] = {kTheta, kOmega};
  out.A.setIdentity();
  out.B.setZero();
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) out.A.block<3, 3>(r[i], r[j]) = rot.A.block<3, 3>(3 * i, 3 * j);
    out.B.block<3, 3>(r[i], 3) = rot.B.block<3, 3>(3 * i, 0);
  }
  const Eigen::Matrix3d I3 = Eigen::Matrix3d::Identity();
  out.A.block<3, 3>(kPos, kVel) = dt * I3;
  out.B.block<3, 3>(kPos, 0) = (0.5 * dt * dt / mass) * I3;
  out.B.block<3, 3>(kVel, 0) = (dt / mass) * I3;
  out.c.setZero();
  out.c.segment<3>(kPos) = 0.5 * dt * dt * gravity_W;
  out.c.segment<3>(kVel) = dt * gravity_W;
}

}  // namespace rpc::mpc
