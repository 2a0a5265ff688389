// Contact schedule of a biped from the planner's LocomotionPlan, as an override
// of the force-based contact detection (contact.source: schedule).
//
// For robot time t = utime * 1e-6 - t_start inside [0, duration] of
// the newest accepted plan, the phase with t_start <= t < t_start + duration gives
//   LEFT_SWING  -> (left, right) = (false, true)
//   RIGHT_SWING -> (true, false)
//   any other   -> (true, true)
// with foot 0 = left and foot 1 = right (config foot_frames order). Outside the
// plan (or with no plan, or a robot without exactly 2 feet) the schedule is
// cleared and the force hysteresis decides.
// Real-time safety: apply() does not allocate; set_plan() copies at most
// kMaxPhases phases into a fixed array.
#pragma once

#include <array>
#include <cstdint>

#include "rpc/estimation/contact_detector.hpp"
#include "rpc/planning/locomotion_plan.hpp"

namespace rpc::estimation {

class ContactSchedule {
 public:
  static constexpr int kMaxPhases = 64;

  explicit ContactSchedule(int num_feet) : num_feet_(num_feet) {}

  /// Replaces the plan (phases beyond kMaxPhases are dropped).
  void set_plan(const rpc::planning::LocomotionPlan& plan);
  /// Sets or clears `contacts`' schedule for the sample at `utime` [us].
  void apply(int64_t utime, ContactDetector& contacts) const;
  bool has_plan() const { return num_phases_ > 0; }

 private:
  struct Phase {
    double t_start = 0.0;
    double duration = 0.0;
    rpc::planning::PhaseType type = rpc::planning::PhaseType::InitialTransfer;
  };
  int num_feet_;
  double t_start_ = 0.0;
  double duration_ = 0.0;
  int num_phases_ = 0;
  std::array<Phase, kMaxPhases> phases_{};
};

}  // namespace rpc::estimation
