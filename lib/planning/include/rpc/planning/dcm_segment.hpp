// One piece of a DCM reference and the CoM it induces, in closed form.
//
// DCM xi = x + xdot / omega (LIPM with VRP r: xi_dot = omega (xi - r)); the CoM follows
//   xdot = -omega (x - xi)                                                   (1)
// Piece kinds, tau = t - t0 in [0, T]:
//  * Exponential (constant VRP r):  xi(tau) = r + c e^{omega tau},  c = xi(0) - r.
//    Solution of (1): x = r + (c/2) e^{omega tau} + (x0 - r - c/2) e^{-omega tau}.
//    (c = 0 gives a constant DCM, used for the final settle.)
//  * Cubic (double-support blend): xi(tau) = P(tau), a cubic Hermite polynomial.
//    Particular solution of (1): x_p = P - P'/omega + P''/omega^2 - P'''/omega^3, so
//    x = x_p + (x0 - x_p(0)) e^{-omega tau}.
// x0 is the CoM at the start of the piece (propagated from the previous piece), so the CoM
// is exact (no numerical integration) and C1 across pieces.
// Evaluation clamps tau to [0, T]. Allocation-free.
#pragma once

#include <Eigen/Core>

#include "rpc/interp/hermite_curve_vec.hpp"

namespace rpc::planning {

class DcmSegment {
 public:
  DcmSegment() = default;
  static DcmSegment exponential(double t0, double duration, const Eigen::Vector3d& vrp,
                                const Eigen::Vector3d& dcm_start, const Eigen::Vector3d& com_start,
                                double omega);
  static DcmSegment cubic(double t0, double duration, const Eigen::Vector3d& dcm_start,
                          const Eigen::Vector3d& dcm_vel_start, const Eigen::Vector3d& dcm_end,
                          const Eigen::Vector3d& dcm_vel_end, const Eigen::Vector3d& com_start,
                          double omega);

  void dcm(double t, Eigen::Vector3d& pos, Eigen::Vector3d& vel) const;
  void com(double t, Eigen::Vector3d& pos, Eigen::Vector3d& vel) const;
  double t0() const { return t0_; }
  double t1() const { return t0_ + duration_; }
  double duration() const { return duration_; }

 private:
  double tau(double t) const;

  bool is_cubic_ = false;
  double t0_ = 0.0, duration_ = 0.0, omega_ = 1.0;
  Eigen::Vector3d vrp_ = Eigen::Vector3d::Zero();    // exponential: r
  Eigen::Vector3d c_ = Eigen::Vector3d::Zero();      // exponential: xi(0) - r
  Eigen::Vector3d com_k_ = Eigen::Vector3d::Zero();  // coefficient of e^{-omega tau}
  rpc::interp::HermiteCurveVec<3> cubic_;            // cubic: P(tau) on [0, T]
};

}  // namespace rpc::planning
