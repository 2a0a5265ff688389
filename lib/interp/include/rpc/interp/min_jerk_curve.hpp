// Scalar minimum-jerk (quintic) curve on [t0, t1] with end position, velocity, acceleration.
//
//   tau = t - t0, T = t1 - t0, p(tau) = sum_{k=0..5} a_k tau^k,
//   a0 = p0, a1 = v0, a2 = acc0 / 2, and with D = p1 - p0:
//   a3 = ( 20 D - (8 v1 + 12 v0) T - (3 acc0 -   acc1) T^2) / (2 T^3)
//   a4 = (-30 D + (14 v1 + 16 v0) T + (3 acc0 - 2 acc1) T^2) / (2 T^4)
//   a5 = ( 12 D -  6 (v1 + v0)   T + (  acc1 -   acc0) T^2) / (2 T^5)
// (the unique quintic meeting the six boundary conditions; it minimises the integral of
// the squared jerk). Clamping outside [t0, t1]: see curve_time.hpp.
// Real-time safe: evaluation is allocation-free.
#pragma once

#include <array>

#include "rpc/interp/scalar_sample.hpp"

namespace rpc::interp {

class MinJerkCurve {
 public:
  MinJerkCurve() = default;
  /// Throws std::invalid_argument unless t1 > t0.
  MinJerkCurve(double t0, double t1, double p0, double v0, double acc0, double p1, double v1,
               double acc1);

  ScalarSample evaluate(double t) const;
  double position(double t) const { return evaluate(t).pos; }
  double velocity(double t) const { return evaluate(t).vel; }
  double acceleration(double t) const { return evaluate(t).acc; }
  double t0() const { return t0_; }
  double t1() const { return t1_; }

  /// Coefficients a0..a5 of the formula above (shared with MinJerkCurveVec).
  template <typename V>
  static std::array<V, 6> coefficients(double T, const V& p0, const V& v0, const V& acc0,
                                       const V& p1, const V& v1, const V& acc1) {
    const double T2 = T * T, T3 = T2 * T;
    const V D = p1 - p0;
    return {
        p0,
        v0,
        0.5 * acc0,
        (20.0 * D - (8.0 * v1 + 12.0 * v0) * T - (3.0 * acc0 - acc1) * T2) / (2.0 * T3),
        (-30.0 * D + (14.0 * v1 + 16.0 * v0) * T + (3.0 * acc0 - 2.0 * acc1) * T2) / (2.0 * T3 * T),
        (12.0 * D - 6.0 * (v1 + v0) * T + (acc1 - acc0) * T2) / (2.0 * T3 * T2)};
  }

 private:
  double t0_ = 0.0, t1_ = 1.0;
  std::array<double, 6> c_{{0.0, 0.0, 0.0, 0.0, 0.0, 0.0}};
};

}  // namespace rpc::interp
