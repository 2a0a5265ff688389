#include "rpc/interp/min_jerk_curve.hpp"

#include "rpc/interp/curve_time.hpp"
#include "rpc/interp/polynomial_eval.hpp"

namespace rpc::interp {

MinJerkCurve::MinJerkCurve(double t0, double t1, double p0, double v0, double acc0, double p1,
                           double v1, double acc1)
    : t0_(t0), t1_(t1) {
  check_interval(t0, t1, "MinJerkCurve");
  c_ = coefficients<double>(t1 - t0, p0, v0, acc0, p1, v1, acc1);
}

ScalarSample MinJerkCurve::evaluate(double t) const {
  ScalarSample s;
  polynomial_eval(c_, clamped_elapsed(t, t0_, t1_), s.pos, s.vel, s.acc);
  return s;
}

}  // namespace rpc::interp
