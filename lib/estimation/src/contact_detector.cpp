#include "rpc/estimation/contact_detector.hpp"

#include <stdexcept>
#include <string>

namespace rpc::estimation {

ContactDetector::ContactDetector(int num_feet, double force_on, double force_off)
    : num_feet_(num_feet), force_on_(force_on), force_off_(force_off) {
  if (num_feet < 1 || num_feet > kMaxFeet) {
    throw std::invalid_argument("ContactDetector: num_feet " + std::to_string(num_feet) +
                                " not in [1, " + std::to_string(kMaxFeet) + "]");
  }
  if (!(force_off > 0.0 && force_off < force_on)) {
    throw std::invalid_argument("ContactDetector: need 0 < force_off < force_on");
  }
}

void ContactDetector::update(const double* normal_force) {
  for (int i = 0; i < num_feet_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (force_state_[k]) {
      if (normal_force[i] < force_off_) force_state_[k] = false;
    } else if (normal_force[i] > force_on_) {
      force_state_[k] = true;
    }
    const bool now = schedule_active_ ? schedule_[k] : force_state_[k];
    touchdown_[k] = now && !contact_[k];
    contact_[k] = now;
  }
}

void ContactDetector::set_schedule(const bool* contact) {
  for (int i = 0; i < num_feet_; ++i) schedule_[static_cast<std::size_t>(i)] = contact[i];
  schedule_active_ = true;
}

int ContactDetector::num_contacts() const {
  int n = 0;
  for (int i = 0; i < num_feet_; ++i) n += contact_[static_cast<std::size_t>(i)] ? 1 : 0;
  return n;
}

void ContactDetector::reset() {
  force_state_.fill(false);
  contact_.fill(false);
  touchdown_.fill(false);
}

}  // namespace rpc::estimation
