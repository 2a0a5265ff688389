// Contact models of the MPC and their linearised cones, in the contact frame C (normal z_C).
//
// Point contact (quadruped feet): u = f (3). Rows a' f_C >= b:
//   friction pyramid   mu f_z - f_x >= 0,  mu f_z + f_x >= 0,  mu f_z - f_y >= 0,  mu f_z + f_y >=
//   0 normal bounds      -f_z >= -fz_max,    f_z >= fz_min  (the last row only when fz_min > 0:
//                      with fz_min = 0 the pyramid already implies f_z >= 0)
// Surface contact (humanoid soles, rectangle of half-length X along x_C, half-width Y along
// y_C, centred at the contact point): u = [f; m] (6), force and moment about the rectangle
// centre. Contact wrench cone of the rectangle (Caron, Pham, Nakamura, "Stability of surface
// contacts for humanoid robots: closed-form formulae of the contact wrench cone for
// rectangular support areas", ICRA 2015): the pyramid rows above, plus
//   CoP in the rectangle  Y f_z -+ m_x >= 0,  X f_z -+ m_y >= 0      (CoP = (-m_y, m_x) / f_z)
//   yaw friction          tau_min <= m_z <= tau_max,
//     tau_min = -mu (X+Y) f_z + |Y f_x - mu m_x| + |X f_y - mu m_y|
//     tau_max =  mu (X+Y) f_z - |Y f_x + mu m_x| - |X f_y + mu m_y|
//   i.e. for sx, sy in {-1, +1} (8 rows):
//      mu (X+Y) f_z - sx (Y f_x - mu m_x) - sy (X f_y - mu m_y) + m_z >= 0
//      mu (X+Y) f_z - sx (Y f_x + mu m_x) - sy (X f_y + mu m_y) - m_z >= 0
//   and the normal bounds.
// World rows: with R_WC the contact orientation, f_C = R_WC' f_W, m_C = R_WC' m_W, so the
// world row is a_W = [R_WC a_f; R_WC a_m].
#pragma once

#include <Eigen/Core>
#include <string>

namespace rpc::mpc {

enum class ContactType { Point, Surface };

/// One contact of the robot (a foot). Validated by validate().
struct ContactSpec {
  std::string name;
  ContactType type = ContactType::Point;
  double mu = 0.6;            ///< friction coefficient (> 0)
  double fz_min = 0.0;        ///< minimum normal force in stance [N] (>= 0)
  double fz_max = 150.0;      ///< maximum normal force [N] (> fz_min)
  double half_length = 0.08;  ///< surface only: half-size along x_C [m] (> 0)
  double half_width = 0.04;   ///< surface only: half-size along y_C [m] (> 0)

  int dim() const { return type == ContactType::Point ? 3 : 6; }
  /// Number of cone rows (see above): point 5 (+1), surface 17 (+1) with fz_min > 0.
  int num_rows() const { return (type == ContactType::Point ? 5 : 17) + (fz_min > 0.0 ? 1 : 0); }
  /// Throws std::invalid_argument naming the contact and the bad field.
  void validate() const;
};

constexpr int kMaxContactDim = 6;
constexpr int kMaxConeRows = 18;
using ConeMatrix = Eigen::Matrix<double, kMaxConeRows, kMaxContactDim>;
using ConeVector = Eigen::Matrix<double, kMaxConeRows, 1>;

/// Local rows: the first num_rows() rows of A (first dim() columns) and b, A u_C >= b.
/// Unused entries are zero. Allocation-free.
void local_cone(const ContactSpec& spec, ConeMatrix& A, ConeVector& b);

}  // namespace rpc::mpc
