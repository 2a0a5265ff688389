// PointContact: 3-D contact force at a frame origin (e.g. a quadruped foot).
//
//   F = f_W (3, WORLD frame, N), applied at the frame origin;
//   Jc = linear rows of the world-aligned frame Jacobian (3 x nv),
//   Jc_dot_v = linear classical acceleration bias of the frame origin.
// Cone (6 rows), written in the contact surface frame C (f_C = R_WC^T f_W; the
// surface normal is z_C; default R_WC = I, flat ground):
//   f_z >= 0,  mu f_z - f_x >= 0,  mu f_z + f_x >= 0,  mu f_z - f_y >= 0,
//   mu f_z + f_y >= 0,  -f_z >= -max_fz,        i.e. U = U_C R_WC^T.
// (mu is used as given: an outer pyramid of the Coulomb cone; pass mu/sqrt(2)
// for the inscribed pyramid.)
#pragma once

#include <string>

#include "rpc/wbc/contact.hpp"

namespace rpc::wbc {

class PointContact : public Contact {
 public:
  static constexpr int kRows = 6;
  PointContact(const rpc::model::RobotSystem& robot, std::string name, const std::string& frame,
               double mu, double max_fz);

  /// Orientation of the contact surface frame in the world (z = surface normal).
  void set_surface_rotation(const Eigen::Matrix3d& R_WC) { R_WC_ = R_WC; }

 protected:
  void compute(const rpc::model::RobotSystem& robot) override;

 private:
  Eigen::Matrix3d R_WC_ = Eigen::Matrix3d::Identity();
};

}  // namespace rpc::wbc
