#include "rpc/mpc/contact_event.hpp"

#include <stdexcept>

namespace rpc::mpc {

const char* to_string(ContactState state) {
  switch (state) {
    case ContactState::Stance:
      return "Stance";
    case ContactState::Swing:
      return "Swing";
    case ContactState::EarlyTouchdown:
      return "EarlyTouchdown";
    case ContactState::LateTouchdown:
      return "LateTouchdown";
  }
  return "Unknown";
}

void ContactEventConfig::validate() const {
  if (!(early_min_progress >= 0.0 && early_min_progress <= 1.0)) {
    throw std::invalid_argument("ContactEventConfig.early_min_progress must be in [0, 1]");
  }
  if (!(late_timeout >= 0.0)) {
    throw std::invalid_argument("ContactEventConfig.late_timeout must be >= 0");
  }
}

ContactState ContactEventDetector::update(double t, bool scheduled_stance, double swing_progress,
                                          bool measured) {
  if (scheduled_stance) {
    switch (state_) {
      case ContactState::Swing:  // the scheduled touchdown has come
        late_since_ = t;
        state_ = measured ? ContactState::Stance : ContactState::LateTouchdown;
        break;
      case ContactState::LateTouchdown:
        if (measured || t - late_since_ >= config_.late_timeout) state_ = ContactState::Stance;
        break;
      case ContactState::EarlyTouchdown:
      case ContactState::Stance:
        state_ = ContactState::Stance;
        break;
    }
    return state_;
  }
  switch (state_) {
    case ContactState::Stance:
    case ContactState::LateTouchdown:  // lift-off (a late foot never landed: swing again)
      state_ = ContactState::Swing;
      break;
    case ContactState::Swing:
      if (measured && swing_progress >= config_.early_min_progress) {
        state_ = ContactState::EarlyTouchdown;
      }
      break;
    case ContactState::EarlyTouchdown:
      break;
  }
  return state_;
}

}  // namespace rpc::mpc
