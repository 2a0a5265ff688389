// Foot contact detection: normal-force thresholds with hysteresis, or an
// externally supplied contact schedule.
//
// Per foot i with normal ground force f_i [N] (world-vertical component of the
// ground's force on the foot):
//   not in contact -> in contact   when f_i > force_on
//   in contact     -> not in contact when f_i < force_off      (force_off < force_on)
// Between the two thresholds the previous decision is kept, so a force hovering
// around one threshold does not chatter.
//
// Override (the controller's contact schedule): while set_schedule() is active
// the scheduled flags are returned as they are, and the force hysteresis keeps
// tracking underneath so clear_schedule() resumes without a jump.
// touchdown(i) is true on the tick foot i went from no contact to contact.
// Real-time safety: update() and the accessors do not allocate.
#pragma once

#include <array>

#include "rpc/estimation/estimator_config.hpp"

namespace rpc::estimation {

class ContactDetector {
 public:
  /// Throws std::invalid_argument unless 0 < force_off < force_on and
  /// 1 <= num_feet <= kMaxFeet.
  ContactDetector(int num_feet, double force_on, double force_off);

  /// One tick: `normal_force` has num_feet() entries [N].
  void update(const double* normal_force);

  /// Use `contact` (num_feet() flags) instead of the forces from the next
  /// update() on, until clear_schedule().
  void set_schedule(const bool* contact);
  void clear_schedule() { schedule_active_ = false; }
  bool schedule_active() const { return schedule_active_; }

  int num_feet() const { return num_feet_; }
  bool contact(int i) const { return contact_[static_cast<std::size_t>(i)]; }
  bool touchdown(int i) const { return touchdown_[static_cast<std::size_t>(i)]; }
  /// Number of feet in contact after the last update().
  int num_contacts() const;
  /// Forgets the history: every foot out of contact.
  void reset();

 private:
  int num_feet_;
  double force_on_;
  double force_off_;
  bool schedule_active_ = false;
  std::array<bool, kMaxFeet> force_state_{};
  std::array<bool, kMaxFeet> schedule_{};
  std::array<bool, kMaxFeet> contact_{};
  std::array<bool, kMaxFeet> touchdown_{};
};

}  // namespace rpc::estimation
