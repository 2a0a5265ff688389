// Vector cosine blend: every coordinate follows CosineInterpolate (same formula, see
// cosine_interpolate.hpp) from p0 at t0 to p1 at t1.
// Dim: Eigen size (3 for a fixed-size Vector3d curve, Eigen::Dynamic for VectorXd).
// Real-time safe: evaluate() writes into caller-owned vectors of the right size and does
// not allocate; position()/velocity()/acceleration() return by value (allocates only when
// Dim == Eigen::Dynamic).
#pragma once

#include <Eigen/Dense>
#include <cmath>

#include "rpc/interp/curve_time.hpp"

namespace rpc::interp {

template <int Dim = Eigen::Dynamic>
class CosineInterpolateVec {
 public:
  using Vector = Eigen::Matrix<double, Dim, 1>;

  CosineInterpolateVec() = default;
  /// Throws std::invalid_argument unless t1 > t0 and p0, p1 have equal sizes.
  CosineInterpolateVec(double t0, double t1, const Vector& p0, const Vector& p1)
      : t0_(t0), t1_(t1), p0_(p0), dp_(p1 - p0) {
    check_interval(t0, t1, "CosineInterpolateVec");
    if (p0.size() != p1.size()) throw std::invalid_argument("CosineInterpolateVec: sizes");
  }

  /// pos, vel, acc must already have size dim() (Dynamic) — then no allocation.
  void evaluate(double t, Vector& pos, Vector& vel, Vector& acc) const {
    const double T = t1_ - t0_;
    const double a = M_PI * clamped_elapsed(t, t0_, t1_) / T;
    pos = p0_ + (0.5 * (1.0 - std::cos(a))) * dp_;
    vel = (0.5 * M_PI / T * std::sin(a)) * dp_;
    acc = (0.5 * M_PI * M_PI / (T * T) * std::cos(a)) * dp_;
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
  Eigen::Index dim() const { return p0_.size(); }
  double t0() const { return t0_; }
  double t1() const { return t1_; }

 private:
  double t0_ = 0.0, t1_ = 1.0;
  Vector p0_ = Vector::Zero(Dim == Eigen::Dynamic ? 0 : Dim);
  Vector dp_ = Vector::Zero(Dim == Eigen::Dynamic ? 0 : Dim);
};

}  // namespace rpc::interp
