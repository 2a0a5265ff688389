// MaxNormalForceManager: ramps a contact's maximum normal force linearly
// between two values (contact transitions: 0 -> full on touchdown, full -> 0
// before lift-off), so the WBC redistributes the load smoothly.
// Real-time safety: no allocation.
#pragma once

#include <algorithm>

#include "rpc/wbc/contact.hpp"

namespace rpc::controller {

class MaxNormalForceManager {
 public:
  explicit MaxNormalForceManager(rpc::wbc::Contact& contact, double full)
      : contact_(contact), full_(full), from_(full), to_(full) {}

  void ramp(double t0, double duration, double from, double to) {
    t0_ = t0;
    duration_ = std::max(duration, 1e-9);
    from_ = from;
    to_ = to;
  }
  void ramp_to_full(double t0, double duration) { ramp(t0, duration, contact_.max_normal_force(), full_); }
  void ramp_to_zero(double t0, double duration) { ramp(t0, duration, contact_.max_normal_force(), 0.0); }
  void update(double t) {
    const double s = std::clamp((t - t0_) / duration_, 0.0, 1.0);
    contact_.set_max_normal_force(from_ + s * (to_ - from_));
  }
  bool done(double t) const { return t >= t0_ + duration_; }
  double full() const { return full_; }
  rpc::wbc::Contact& contact() { return contact_; }

 private:
  rpc::wbc::Contact& contact_;
  double full_, from_, to_;
  double t0_ = 0.0, duration_ = 1e-9;
};

}  // namespace rpc::controller
