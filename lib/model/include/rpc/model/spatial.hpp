// Spatial (6-D) algebra used by the rigid-body algorithms of rpc::model.
//
// Conventions (used everywhere in rpc::model):
//   * 6-vectors are ordered [linear; angular] (Pinocchio's order, NOT MuJoCo's).
//   * A Motion (v, w) expressed in frame A at A's origin: w is the angular
//     velocity, v the velocity of the body-fixed point that currently coincides
//     with A's origin. A Force (f, n): f the force, n the moment about A's origin.
//   * SE3 X_AB = (R_AB, p_AB) maps coordinates in B to coordinates in A:
//     x_A = R_AB x_B + p_AB.
//   * Inertia stores (m, h = m c, I_O) about the origin O of its frame, with c the
//     centre of mass and I_O the rotational inertia about O. In this form the
//     composite inertia of several bodies in one frame is a plain sum.
// All types are fixed-size Eigen; nothing here allocates. Units: SI.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace rpc::model {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// Skew-symmetric matrix [a]x with [a]x b = a x b.
inline Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return S;
}

/// Spatial motion vector (twist or spatial acceleration), [linear; angular].
struct Motion {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();  ///< linear part [m/s]
  Eigen::Vector3d w = Eigen::Vector3d::Zero();  ///< angular part [rad/s]

  Motion() = default;
  Motion(const Eigen::Vector3d& lin, const Eigen::Vector3d& ang) : v(lin), w(ang) {}

  Motion operator+(const Motion& o) const { return {v + o.v, w + o.w}; }
  Motion& operator+=(const Motion& o) {
    v += o.v;
    w += o.w;
    return *this;
  }
  Motion operator*(double s) const { return {v * s, w * s}; }
  /// Motion cross product (this x m): derivative of m in a frame moving with this.
  Motion cross(const Motion& m) const { return {w.cross(m.v) + v.cross(m.w), w.cross(m.w)}; }
  Vector6d vector() const {
    Vector6d out;
    out << v, w;
    return out;
  }
};

/// Spatial force vector (wrench or momentum), [force; moment].
struct Force {
  Eigen::Vector3d f = Eigen::Vector3d::Zero();  ///< force [N]
  Eigen::Vector3d n = Eigen::Vector3d::Zero();  ///< moment about the origin [N m]

  Force() = default;
  Force(const Eigen::Vector3d& lin, const Eigen::Vector3d& ang) : f(lin), n(ang) {}

  Force& operator+=(const Force& o) {
    f += o.f;
    n += o.n;
    return *this;
  }
  Force operator+(const Force& o) const { return {f + o.f, n + o.n}; }
  /// Power pairing m . f.
  double dot(const Motion& m) const { return f.dot(m.v) + n.dot(m.w); }
  Vector6d vector() const {
    Vector6d out;
    out << f, n;
    return out;
  }
};

/// Force cross product m x* f.
inline Force cross_force(const Motion& m, const Force& f) {
  return {m.w.cross(f.f), m.w.cross(f.n) + m.v.cross(f.f)};
}

/// Rigid transform X_AB (rotation R_AB, translation p_AB of B's origin in A).
struct SE3 {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();

  SE3() = default;
  SE3(const Eigen::Matrix3d& rot, const Eigen::Vector3d& trans) : R(rot), p(trans) {}

  /// X_AC = X_AB * X_BC.
  SE3 operator*(const SE3& X_BC) const { return {R * X_BC.R, R * X_BC.p + p}; }
  SE3 inverse() const { return {R.transpose(), -(R.transpose() * p)}; }
  /// Point in B -> point in A.
  Eigen::Vector3d act_point(const Eigen::Vector3d& x_B) const { return R * x_B + p; }
  /// Motion in B -> motion in A.
  Motion act(const Motion& m) const {
    const Eigen::Vector3d w_A = R * m.w;
    return {R * m.v + p.cross(w_A), w_A};
  }
  /// Force in B -> force in A.
  Force act(const Force& f) const {
    const Eigen::Vector3d f_A = R * f.f;
    return {f_A, R * f.n + p.cross(f_A)};
  }
};

/// Spatial inertia about the origin of the frame it is expressed in.
struct Inertia {
  double m = 0.0;                                 ///< mass [kg]
  Eigen::Vector3d h = Eigen::Vector3d::Zero();    ///< first moment m*c [kg m]
  Eigen::Matrix3d I_O = Eigen::Matrix3d::Zero();  ///< rotational inertia about O [kg m^2]

  /// From mass, centre of mass c and rotational inertia about the CoM, all in
  /// this frame.
  static Inertia from_com(double mass, const Eigen::Vector3d& c, const Eigen::Matrix3d& I_c) {
    Inertia Y;
    Y.m = mass;
    Y.h = mass * c;
    Y.I_O = I_c + mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
    return Y;
  }
  Inertia& operator+=(const Inertia& o) {
    m += o.m;
    h += o.h;
    I_O += o.I_O;
    return *this;
  }
  /// Momentum of a body moving with twist v (both in this frame).
  Force operator*(const Motion& v) const {
    return {m * v.v - h.cross(v.w), I_O * v.w + h.cross(v.v)};
  }
  /// Centre of mass (requires m > 0).
  Eigen::Vector3d com() const { return h / m; }
  /// Rotational inertia about the centre of mass (requires m > 0).
  Eigen::Matrix3d inertia_about_com() const {
    const Eigen::Vector3d c = com();
    return I_O - m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  }
  /// The same inertia expressed in A, given X_AB with this inertia in B.
  Inertia transformed(const SE3& X_AB) const {
    if (m <= 0.0) {
      Inertia Y;
      Y.I_O = X_AB.R * I_O * X_AB.R.transpose();
      return Y;
    }
    const Eigen::Vector3d c_A = X_AB.act_point(com());
    return from_com(m, c_A, X_AB.R * inertia_about_com() * X_AB.R.transpose());
  }
};

}  // namespace rpc::model
