#include "rpc/interp/cosine_interpolate.hpp"

#include <cmath>

#include "rpc/interp/curve_time.hpp"

namespace rpc::interp {

CosineInterpolate::CosineInterpolate(double t0, double t1, double p0, double p1)
    : t0_(t0), t1_(t1), p0_(p0), p1_(p1) {
  check_interval(t0, t1, "CosineInterpolate");
}

ScalarSample CosineInterpolate::evaluate(double t) const {
  const double T = t1_ - t0_;
  const double a = M_PI * clamped_elapsed(t, t0_, t1_) / T;
  const double dp = p1_ - p0_;
  ScalarSample s;
  s.pos = p0_ + dp * 0.5 * (1.0 - std::cos(a));
  s.vel = dp * 0.5 * M_PI / T * std::sin(a);
  s.acc = dp * 0.5 * M_PI * M_PI / (T * T) * std::cos(a);
  return s;
}

}  // namespace rpc::interp
