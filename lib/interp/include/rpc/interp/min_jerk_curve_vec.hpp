// Vector minimum-jerk curve: each coordinate is a MinJerkCurve (formula in
// min_jerk_curve.hpp) with end positions, velocities and accelerations.
// Dim: Eigen size (3 for Vector3d, Eigen::Dynamic for VectorXd, e.g. a joint posture).
// Clamping outside [t0, t1]: see curve_time.hpp.
// Real-time safe: evaluate() into caller-owned vectors of size dim() does not allocate.
#pragma once

#include <Eigen/Dense>
#include <array>

#include "rpc/interp/curve_time.hpp"
#include "rpc/interp/min_jerk_curve.hpp"
#include "rpc/interp/polynomial_eval.hpp"

namespace rpc::interp {

template <int Dim = Eigen::Dynamic>
class MinJerkCurveVec {
 public:
  using Vector = Eigen::Matrix<double, Dim, 1>;

  MinJerkCurveVec() { c_.fill(Vector::Zero(Dim == Eigen::Dynamic ? 0 : Dim)); }
  /// Throws std::invalid_argument unless t1 > t0 and all vectors have the same size.
  MinJerkCurveVec(double t0, double t1, const Vector& p0, const Vector& v0, const Vector& acc0,
                  const Vector& p1, const Vector& v1, const Vector& acc1)
      : t0_(t0), t1_(t1) {
    check_interval(t0, t1, "MinJerkCurveVec");
    const Eigen::Index n = p0.size();
    if (v0.size() != n || acc0.size() != n || p1.size() != n || v1.size() != n ||
        acc1.size() != n) {
      throw std::invalid_argument("MinJerkCurveVec: vector sizes differ");
    }
    c_ = MinJerkCurve::coefficients<Vector>(t1 - t0, p0, v0, acc0, p1, v1, acc1);
  }
  /// Rest-to-rest convenience: zero end velocities and accelerations.
  MinJerkCurveVec(double t0, double t1, const Vector& p0, const Vector& p1)
      : MinJerkCurveVec(t0, t1, p0, Vector::Zero(p0.size()), Vector::Zero(p0.size()), p1,
                        Vector::Zero(p0.size()), Vector::Zero(p0.size())) {}

  void evaluate(double t, Vector& pos, Vector& vel, Vector& acc) const {
    polynomial_eval(c_, clamped_elapsed(t, t0_, t1_), pos, vel, acc);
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
  Eigen::Index dim() const { return c_[0].size(); }
  double t0() const { return t0_; }
  double t1() const { return t1_; }

 private:
  double t0_ = 0.0, t1_ = 1.0;
  std::array<Vector, 6> c_;
};

}  // namespace rpc::interp
