// Scalar cubic Hermite curve on [t0, t1] with end positions and end velocities.
//
//   tau = t - t0, T = t1 - t0,  p(tau) = a0 + a1 tau + a2 tau^2 + a3 tau^3,
//   a0 = p0, a1 = v0, a2 = (3 (p1 - p0)/T - 2 v0 - v1) / T, a3 = (2 (p0 - p1)/T + v0 + v1) / T^2
// equivalent to the basis form p = h00 p0 + h10 T v0 + h01 p1 + h11 T v1.
// Velocities in value units per second. Clamping outside [t0, t1]: see curve_time.hpp.
// Real-time safe: evaluation is allocation-free.
#pragma once

#include <array>

#include "rpc/interp/scalar_sample.hpp"

namespace rpc::interp {

class HermiteCurve {
 public:
  HermiteCurve() = default;
  /// Throws std::invalid_argument unless t1 > t0.
  HermiteCurve(double t0, double t1, double p0, double v0, double p1, double v1);

  ScalarSample evaluate(double t) const;
  double position(double t) const { return evaluate(t).pos; }
  double velocity(double t) const { return evaluate(t).vel; }
  double acceleration(double t) const { return evaluate(t).acc; }
  double t0() const { return t0_; }
  double t1() const { return t1_; }

 private:
  double t0_ = 0.0, t1_ = 1.0;
  std::array<double, 4> c_{{0.0, 0.0, 0.0, 0.0}};
};

}  // namespace rpc::interp
