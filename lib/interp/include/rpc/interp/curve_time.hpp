// Time handling shared by every curve of rpc::interp.
//
// Every curve is defined on [t0, t1] (seconds, t1 > t0). Clamping convention: a query
// outside [t0, t1] is evaluated at the nearest end, i.e. position, velocity and
// acceleration all equal their values at t0 (for t < t0) or t1 (for t > t1). Velocities are
// therefore continuous across the ends; a caller that wants a curve to come to rest sets
// zero end velocity (and acceleration).
#pragma once

#include <algorithm>
#include <stdexcept>
#include <string>

namespace rpc::interp {

/// Elapsed time since t0, clamped to [0, t1 - t0].
inline double clamped_elapsed(double t, double t0, double t1) {
  return std::min(std::max(t, t0), t1) - t0;
}

/// Throws std::invalid_argument unless t1 > t0 (construction-time check).
inline void check_interval(double t0, double t1, const char* who) {
  if (!(t1 > t0)) throw std::invalid_argument(std::string(who) + ": need t1 > t0");
}

}  // namespace rpc::interp
