// SurfaceContact: rectangular flat contact (a foot sole) transmitting a 6-D wrench.
//
//   F = [f_W; tau_W] (6): force [N] and moment [N m] about the sole-frame origin S
//   (the centre of the rectangle), both in WORLD-aligned axes, so that the wrench
//   pairs with the world-aligned frame Jacobian: Jc = J_S (6 x nv, [v; w]),
//   Jc_dot_v = classical acceleration bias of S.
// Cone (Caron, Pham, Nakamura 2015, "Stability of surface contacts for humanoid
// robots"), written for the local wrench w_S = [f; tau] = [R^T f_W; R^T tau_W]
// (R = R_WS, sole normal z_S, half-length X along x_S, half-width Y along y_S):
//   unilateral      f_z >= 0                                            (1 row)
//   Coulomb         |f_x| <= mu f_z,  |f_y| <= mu f_z                   (4 rows)
//   CoP in the sole |tau_x| <= Y f_z, |tau_y| <= X f_z                  (4 rows)
//                   (CoP p_x = -tau_y/f_z, p_y = tau_x/f_z)
//   yaw friction    tau_min <= tau_z <= tau_max with
//     tau_min = -mu(X+Y) f_z + |Y f_x - mu tau_x| + |X f_y - mu tau_y|
//     tau_max = +mu(X+Y) f_z - |Y f_x + mu tau_x| - |X f_y + mu tau_y|
//     expanded over the 4 sign pairs (s1, s2) of each absolute value:  (8 rows)
//       tau_z + mu(X+Y) f_z - s1 (Y f_x - mu tau_x) - s2 (X f_y - mu tau_y) >= 0
//      -tau_z + mu(X+Y) f_z - s1 (Y f_x + mu tau_x) - s2 (X f_y + mu tau_y) >= 0
//   normal bound    -f_z >= -max_fz                                     (1 row)
// i.e. the set of wrenches produced by friction-pyramid forces at the four corners.
// U = U_S blockdiag(R^T, R^T) (18 x 6), lower = [0 ... 0, -max_fz].
#pragma once

#include <string>

#include "rpc/wbc/contact.hpp"

namespace rpc::wbc {

class SurfaceContact : public Contact {
 public:
  static constexpr int kRows = 18;
  /// half_length X (along the sole x axis) and half_width Y [m], both > 0.
  SurfaceContact(const rpc::model::RobotSystem& robot, std::string name, const std::string& frame,
                 double mu, double half_length, double half_width, double max_fz);

  double half_length() const { return X_; }
  double half_width() const { return Y_; }
  /// The local cone rows U_S (18 x 6) for the current mu (exposed for tests).
  Eigen::Matrix<double, kRows, 6> local_cone() const;

 protected:
  void compute(const rpc::model::RobotSystem& robot) override;

 private:
  double X_, Y_;
};

}  // namespace rpc::wbc
