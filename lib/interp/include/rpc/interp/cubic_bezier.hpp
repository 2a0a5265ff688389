// Cubic Bezier curve on [t0, t1] through control points P0..P3 (vectors).
//
//   s = (t - t0) / T,
//   B(s)   = (1-s)^3 P0 + 3 (1-s)^2 s P1 + 3 (1-s) s^2 P2 + s^3 P3
//   dB/dt  = [3 (1-s)^2 (P1-P0) + 6 (1-s) s (P2-P1) + 3 s^2 (P3-P2)] / T
//   d2B/dt2= [6 (1-s) (P2 - 2 P1 + P0) + 6 s (P3 - 2 P2 + P1)] / T^2
// so B(t0) = P0, B(t1) = P3, dB/dt(t0) = 3 (P1 - P0)/T, dB/dt(t1) = 3 (P3 - P2)/T.
// Dim: Eigen size (3 for Vector3d, Eigen::Dynamic for VectorXd).
// Clamping outside [t0, t1]: see curve_time.hpp.
// Real-time safe: evaluate() into caller-owned vectors of size dim() does not allocate.
#pragma once

#include <Eigen/Dense>
#include <array>

#include "rpc/interp/curve_time.hpp"

namespace rpc::interp {

template <int Dim = Eigen::Dynamic>
class CubicBezier {
 public:
  using Vector = Eigen::Matrix<double, Dim, 1>;

  CubicBezier() { P_.fill(Vector::Zero(Dim == Eigen::Dynamic ? 0 : Dim)); }
  /// Throws std::invalid_argument unless t1 > t0 and all points have the same size.
  CubicBezier(double t0, double t1, const Vector& P0, const Vector& P1, const Vector& P2,
              const Vector& P3)
      : t0_(t0), t1_(t1), P_{{P0, P1, P2, P3}} {
    check_interval(t0, t1, "CubicBezier");
    if (P1.size() != P0.size() || P2.size() != P0.size() || P3.size() != P0.size()) {
      throw std::invalid_argument("CubicBezier: control point sizes differ");
    }
  }

  void evaluate(double t, Vector& pos, Vector& vel, Vector& acc) const {
    const double T = t1_ - t0_;
    const double s = clamped_elapsed(t, t0_, t1_) / T, r = 1.0 - s;
    pos = (r * r * r) * P_[0] + (3.0 * r * r * s) * P_[1] + (3.0 * r * s * s) * P_[2] +
          (s * s * s) * P_[3];
    vel = ((3.0 * r * r) * (P_[1] - P_[0]) + (6.0 * r * s) * (P_[2] - P_[1]) +
           (3.0 * s * s) * (P_[3] - P_[2])) /
          T;
    acc = ((6.0 * r) * (P_[2] - 2.0 * P_[1] + P_[0]) + (6.0 * s) * (P_[3] - 2.0 * P_[2] + P_[1])) /
          (T * T);
  }
  Vector position(double t) const {
    Vector p(dim()), v(dim()), a(dim());
    evaluate(t, p, v, a);
    return p;
  }
  Vector velocity(double t) const {
    Vector p(dim()), v(dim()), a(dim());
    evaluate(t, p, v, a);
    return v;
  }
  Vector acceleration(double t) const {
    Vector p(dim()), v(dim()), a(dim());
    evaluate(t, p, v, a);
    return a;
  }
  Eigen::Index dim() const { return P_[0].size(); }
  double t0() const { return t0_; }
  double t1() const { return t1_; }
  const Vector& control_point(int i) const { return P_[static_cast<std::size_t>(i)]; }

 private:
  double t0_ = 0.0, t1_ = 1.0;
  std::array<Vector, 4> P_;
};

}  // namespace rpc::interp
