// Scalar cosine (half-period) blend from p0 at t0 to p1 at t1.
//
//   s = (t - t0) / T,  T = t1 - t0,
//   p(t)   = p0 + (p1 - p0) (1 - cos(pi s)) / 2
//   p'(t)  = (p1 - p0) pi / (2T) sin(pi s)
//   p''(t) = (p1 - p0) pi^2 / (2T^2) cos(pi s)
// Zero velocity at both ends. Clamping outside [t0, t1]: see curve_time.hpp.
// Real-time safe: evaluation is allocation-free.
#pragma once

#include "rpc/interp/scalar_sample.hpp"

namespace rpc::interp {

class CosineInterpolate {
 public:
  CosineInterpolate() = default;
  /// Throws std::invalid_argument unless t1 > t0.
  CosineInterpolate(double t0, double t1, double p0, double p1);

  ScalarSample evaluate(double t) const;
  double position(double t) const { return evaluate(t).pos; }
  double velocity(double t) const { return evaluate(t).vel; }
  double acceleration(double t) const { return evaluate(t).acc; }
  double t0() const { return t0_; }
  double t1() const { return t1_; }

 private:
  double t0_ = 0.0, t1_ = 1.0, p0_ = 0.0, p1_ = 0.0;
};

}  // namespace rpc::interp
