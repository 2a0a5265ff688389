// Orientation curve on [t0, t1] from q0 to q1 with prescribed end angular velocities:
// the cumulative cubic Hermite/Bezier quaternion curve of Kim, Kim & Shin ("A general
// construction scheme for unit quaternion curves with simple high order derivatives",
// SIGGRAPH 1995), built on exponential coordinates of relative rotations:
//
//   s = (t - t0)/T,   q(t) = q0 * exp(w1 b1(s)) * exp(w2 b2(s)) * exp(w3 b3(s))
//   b1 = 1 - (1-s)^3,  b2 = 3 s^2 - 2 s^3,  b3 = s^3       (cumulative Bernstein basis)
//   w1 = R0' omega0 T/3,  w3 = R1' omega1 T/3,  w2 = log(exp(w1)^-1 q0^-1 q1 exp(w3)^-1)
//
// Each factor turns about a fixed axis, so with u1 = R0 w1, u2 = R(q0 exp(w1 b1)) w2,
// u3 = R(q0 exp(w1 b1) exp(w2 b2)) w3 the world-frame angular velocity and acceleration are
//   omega = (u1 b1' + u2 b2' + u3 b3') / T
//   alpha = (u1 b1'' + u2 b2'' + u3 b3'' + (u1 b1') x u2 b2' + (u1 b1' + u2 b2') x u3 b3') / T^2
// (' = d/ds). Hence q(t0) = q0, q(t1) = q1 (same rotation; the sign of the quaternion may
// differ), omega(t0) = omega0, omega(t1) = omega1. End angular accelerations are not
// prescribed. The relative rotation q0^-1 q1 is taken along the short way (angle <= pi).
//
// Frames and units: q maps body to world (Eigen convention), angular velocities omega0,
// omega1 and outputs are in the WORLD frame, rad/s and rad/s^2.
// Clamping outside [t0, t1]: see curve_time.hpp. Real-time safe: evaluation allocation-free.
#pragma once

#include <Eigen/Geometry>

namespace rpc::interp {

class HermiteQuaternionCurve {
 public:
  HermiteQuaternionCurve() = default;
  /// Throws std::invalid_argument unless t1 > t0. q0, q1 need not be normalised.
  HermiteQuaternionCurve(double t0, double t1, const Eigen::Quaterniond& q0,
                         const Eigen::Vector3d& omega0, const Eigen::Quaterniond& q1,
                         const Eigen::Vector3d& omega1);

  void evaluate(double t, Eigen::Quaterniond& q, Eigen::Vector3d& omega,
                Eigen::Vector3d& alpha) const;
  Eigen::Quaterniond orientation(double t) const;
  Eigen::Vector3d angular_velocity(double t) const;
  Eigen::Vector3d angular_acceleration(double t) const;
  double t0() const { return t0_; }
  double t1() const { return t1_; }

 private:
  double t0_ = 0.0, t1_ = 1.0;
  Eigen::Quaterniond q0_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d w1_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d w2_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d w3_ = Eigen::Vector3d::Zero();
};

}  // namespace rpc::interp
