// Vector cubic Hermite curve: each coordinate is a HermiteCurve (formula in
// hermite_curve.hpp) with end positions p0, p1 and end velocities v0, v1 (units/s).
// Dim: Eigen size (3 for Vector3d, Eigen::Dynamic for VectorXd).
// Clamping outside [t0, t1]: see curve_time.hpp.
// Real-time safe: evaluate() into caller-owned vectors of size dim() does not allocate.
#pragma once

#include <Eigen/Dense>
#include <array>

#include "rpc/interp/curve_time.hpp"
#include "rpc/interp/polynomial_eval.hpp"

namespace rpc::interp {

template <int Dim = Eigen::Dynamic>
class HermiteCurveVec {
 public:
  using Vector = Eigen::Matrix<double, Dim, 1>;

  HermiteCurveVec() { c_.fill(Vector::Zero(Dim == Eigen::Dynamic ? 0 : Dim)); }
  /// Throws std::invalid_argument unless t1 > t0 and all vectors have the same size.
  HermiteCurveVec(double t0, double t1, const Vector& p0, const Vector& v0, const Vector& p1,
                  const Vector& v1)
      : t0_(t0), t1_(t1) {
    check_interval(t0, t1, "HermiteCurveVec");
    if (v0.size() != p0.size() || p1.size() != p0.size() || v1.size() != p0.size()) {
      throw std::invalid_argument("HermiteCurveVec: vector sizes differ");
    }
    const double T = t1 - t0;
    c_[0] = p0;
    c_[1] = v0;
    c_[2] = (3.0 / T) * (p1 - p0) / T - (2.0 * v0 + v1) / T;
    c_[3] = (2.0 / T) * (p0 - p1) / (T * T) + (v0 + v1) / (T * T);
  }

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
  /// Third derivative (constant for a cubic), units/s^3.
  Vector jerk() const { return 6.0 * c_[3]; }
  Eigen::Index dim() const { return c_[0].size(); }
  double t0() const { return t0_; }
  double t1() const { return t1_; }

 private:
  double t0_ = 0.0, t1_ = 1.0;
  std::array<Vector, 4> c_;
};

}  // namespace rpc::interp
