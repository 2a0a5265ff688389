// Scheduled versus measured contact of one foot: early and late touchdown.
//
// Inputs per tick: the gait's scheduled stance, the progress of the scheduled swing (0..1,
// GaitTable::progress) and the estimator's measured contact (STATE.foot_contact).
//   scheduled stance, contact established in this stance           -> Stance
//   scheduled stance, coming from the swing, no contact measured    -> LateTouchdown
//       (no force may be planned on that foot; the swing keeps descending, see
//       SwingTrajectory) until contact is measured, or until late_timeout has passed since
//       the scheduled touchdown (then Stance is assumed: a missing contact sensor must not
//       leave a leg unloaded for a whole stance)
//   scheduled swing, just lifted off                               -> Swing
//   scheduled swing, contact measured at progress >= early_min_progress -> EarlyTouchdown
//       (sticky until the scheduled stance: the foot carries force from now on and its
//       swing trajectory stops; contacts before early_min_progress are lift-off transients
//       and ignored)
// in_contact() is true for Stance and EarlyTouchdown. Allocation-free.
#pragma once

namespace rpc::mpc {

enum class ContactState { Stance, Swing, EarlyTouchdown, LateTouchdown };

const char* to_string(ContactState state);

struct ContactEventConfig {
  double early_min_progress = 0.5;  ///< swing progress before which contact is ignored [0, 1]
  double late_timeout = 0.1;        ///< [s] (>= 0)
  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

class ContactEventDetector {
 public:
  ContactEventDetector() = default;
  explicit ContactEventDetector(const ContactEventConfig& config) : config_(config) {}

  /// Starts in Stance (the robot stands when the gait starts) or Swing.
  void reset(bool stance) { state_ = stance ? ContactState::Stance : ContactState::Swing; }

  /// t: robot time [s]; swing_progress is ignored in scheduled stance.
  ContactState update(double t, bool scheduled_stance, double swing_progress, bool measured);

  ContactState state() const { return state_; }
  bool in_contact() const {
    return state_ == ContactState::Stance || state_ == ContactState::EarlyTouchdown;
  }
  /// Time the current LateTouchdown started (the scheduled touchdown) [s].
  double late_since() const { return late_since_; }

 private:
  ContactEventConfig config_;
  ContactState state_ = ContactState::Stance;
  double late_since_ = 0.0;
};

}  // namespace rpc::mpc
