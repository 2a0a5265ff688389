#include "rpc/wbc/surface_contact.hpp"

#include <stdexcept>

namespace rpc::wbc {

SurfaceContact::SurfaceContact(const rpc::model::RobotSystem& robot, std::string name,
                               const std::string& frame, double mu, double half_length,
                               double half_width, double max_fz)
    : Contact(robot, std::move(name), frame, 6, kRows, mu, max_fz),
      X_(half_length),
      Y_(half_width) {
  if (!(half_length > 0.0) || !(half_width > 0.0)) {
    throw std::invalid_argument("rpc::wbc::SurfaceContact '" + this->name() +
                                "': half_length and half_width must be > 0");
  }
}

Eigen::Matrix<double, SurfaceContact::kRows, 6> SurfaceContact::local_cone() const {
  const double mu = mu_, X = X_, Y = Y_;
  Eigen::Matrix<double, kRows, 6> U = Eigen::Matrix<double, kRows, 6>::Zero();
  // columns: fx fy fz tx ty tz
  U.row(0) << 0, 0, 1, 0, 0, 0;
  U.row(1) << -1, 0, mu, 0, 0, 0;
  U.row(2) << 1, 0, mu, 0, 0, 0;
  U.row(3) << 0, -1, mu, 0, 0, 0;
  U.row(4) << 0, 1, mu, 0, 0, 0;
  U.row(5) << 0, 0, Y, -1, 0, 0;
  U.row(6) << 0, 0, Y, 1, 0, 0;
  U.row(7) << 0, 0, X, 0, -1, 0;
  U.row(8) << 0, 0, X, 0, 1, 0;
  int r = 9;
  for (const double s1 : {1.0, -1.0}) {
    for (const double s2 : {1.0, -1.0}) {
      // tau_z >= tau_min
      U.row(r++) << -s1 * Y, -s2 * X, mu * (X + Y), s1 * mu, s2 * mu, 1.0;
      // tau_z <= tau_max
      U.row(r++) << -s1 * Y, -s2 * X, mu * (X + Y), -s1 * mu, -s2 * mu, -1.0;
    }
  }
  U.row(17) << 0, 0, -1, 0, 0, 0;
  return U;
}

void SurfaceContact::compute(const rpc::model::RobotSystem& robot) {
  Jc_ = robot.frame_jacobian(tracked_frame());
  Jc_dot_v_ = robot.frame_jdot_v(tracked_frame());
  const Eigen::Matrix3d Rt = robot.frame_pose(tracked_frame()).R.transpose();
  const Eigen::Matrix<double, kRows, 6> U_S = local_cone();
  U_.leftCols<3>().noalias() = U_S.leftCols<3>() * Rt;
  U_.rightCols<3>().noalias() = U_S.rightCols<3>() * Rt;
  lower_.setZero();
}

}  // namespace rpc::wbc
