#include "rpc/can/multi_turn_tracker.hpp"

#include <cmath>

namespace rpc::can {

MultiTurnTracker::MultiTurnTracker(double p_min, double p_max) noexcept : span_(p_max - p_min) {}

double MultiTurnTracker::update(double raw) noexcept {
  if (!initialised_) {
    initialised_ = true;
    unwrapped_ = raw;
    last_raw_ = raw;
    return unwrapped_;
  }
  double d = std::fmod(raw - last_raw_, span_);  // in (-S, S)
  if (d >= 0.5 * span_) d -= span_;
  if (d < -0.5 * span_) d += span_;
  unwrapped_ += d;
  last_raw_ = raw;
  return unwrapped_;
}

double MultiTurnTracker::toRaw(double unwrapped) const noexcept {
  const double turns = std::round((unwrapped_ - last_raw_) / span_);
  return unwrapped - turns * span_;
}

}  // namespace rpc::can
