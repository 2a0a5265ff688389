#include "rpc/estimation/contact_schedule.hpp"

#include <algorithm>


namespace rpc::estimation {

void ContactSchedule::set_plan(const rpc::planning::LocomotionPlan& plan) {
  t_start_ = plan.t_start;
  duration_ = plan.duration;
  num_phases_ = std::min<int>(kMaxPhases, static_cast<int>(plan.phases.size()));
  for (int i = 0; i < num_phases_; ++i) {
    const auto& ph = plan.phases[static_cast<std::size_t>(i)];
    phases_[static_cast<std::size_t>(i)] = Phase{ph.t_start, ph.duration, ph.type};
  }
}

void ContactSchedule::apply(int64_t utime, ContactDetector& contacts) const {
  const double t = static_cast<double>(utime) * 1e-6 - t_start_;
  if (num_feet_ != 2 || num_phases_ == 0 || t < 0.0 || t > duration_) {
    contacts.clear_schedule();
    return;
  }
  for (int i = 0; i < num_phases_; ++i) {
    const Phase& ph = phases_[static_cast<std::size_t>(i)];
    if (t < ph.t_start || t >= ph.t_start + ph.duration) continue;
    bool c[2] = {true, true};
    if (ph.type == rpc::planning::PhaseType::LeftSwing) c[0] = false;
    if (ph.type == rpc::planning::PhaseType::RightSwing) c[1] = false;
    contacts.set_schedule(c);
    return;
  }
  contacts.clear_schedule();
}

}  // namespace rpc::estimation
