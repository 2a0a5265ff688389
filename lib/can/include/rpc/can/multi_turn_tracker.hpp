// Multi-turn motor position tracking across the ±P_MAX wrap of the 16-bit position field.
//
// A motor reports its position wrapped into [p_min, p_max] (span S = p_max - p_min). Consecutive
// readings are unwrapped by taking the shortest signed difference modulo S:
//   d = wrap(raw_k - raw_{k-1}) in [-S/2, S/2),   unwrapped_k = unwrapped_{k-1} + d
// This is unambiguous while the true motion between two ACCEPTED readings is below S/2, i.e. the
// motor speed satisfies |v| < S / (2 * dt * (1 + missed)) where dt is the reply period and
// `missed` the number of consecutive lost replies. Example: S = 25 rad, dt = 1 ms -> 12500 rad/s,
// far above any 12-bit velocity range; with 100 lost replies still ~124 rad/s.
// The first reading is taken as-is (the motor is assumed to start within [p_min, p_max] of its
// zero).
//
// Real-time safety: allocation-free, noexcept.
#pragma once

namespace rpc::can {

class MultiTurnTracker {
 public:
  /// Precondition: p_min < p_max.
  MultiTurnTracker(double p_min, double p_max) noexcept;

  /// Feeds one raw reading (rad, motor side) and returns the unwrapped position.
  double update(double raw) noexcept;

  /// Converts an unwrapped position to the raw frame of the latest reading: the result is
  /// `unwrapped - turns * S`, i.e. expressed in the same turn as the last reading (it may lie
  /// outside [p_min, p_max] and will then be clamped by the packer).
  double toRaw(double unwrapped) const noexcept;

  /// Unwrapped position of the latest reading (0 before the first).
  double position() const noexcept { return unwrapped_; }
  /// Unwrapped minus raw of the latest reading: an integer multiple of the span.
  double turnOffset() const noexcept { return unwrapped_ - last_raw_; }
  bool initialised() const noexcept { return initialised_; }
  /// Forgets history; the next reading is taken as-is.
  void reset() noexcept {
    initialised_ = false;
    unwrapped_ = 0.0;
    last_raw_ = 0.0;
  }

 private:
  double span_;
  double unwrapped_ = 0.0;
  double last_raw_ = 0.0;
  bool initialised_ = false;
};

}  // namespace rpc::can
