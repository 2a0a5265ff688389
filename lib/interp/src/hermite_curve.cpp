#include "rpc/interp/hermite_curve.hpp"

#include "rpc/interp/curve_time.hpp"
#include "rpc/interp/polynomial_eval.hpp"

namespace rpc::interp {

HermiteCurve::HermiteCurve(double t0, double t1, double p0, double v0, double p1, double v1)
    : t0_(t0), t1_(t1) {
  check_interval(t0, t1, "HermiteCurve");
  const double T = t1 - t0;
  c_ = {p0, v0, (3.0 * (p1 - p0) / T - 2.0 * v0 - v1) / T,
        (2.0 * (p0 - p1) / T + v0 + v1) / (T * T)};
}

ScalarSample HermiteCurve::evaluate(double t) const {
  ScalarSample s;
  polynomial_eval(c_, clamped_elapsed(t, t0_, t1_), s.pos, s.vel, s.acc);
  return s;
}

}  // namespace rpc::interp
