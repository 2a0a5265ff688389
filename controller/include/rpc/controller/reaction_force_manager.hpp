// ReactionForceManager: the desired reaction force of one WBC contact, from the convex MPC,
// with ramps at contact switches. The contact's max normal force (its MaxNormalForceManager)
// ramps 0 -> full over `ramp` seconds after a touchdown and full -> 0 over the last `ramp`
// seconds before a scheduled lift-off; the desired force (the MPC's) is scaled by the same
// factor so the WBC is never asked for more than the cone allows. In swing the contact is
// inactive and its desired force zero.
// Real-time safety: no allocation.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <limits>

#include "rpc/controller/max_normal_force_manager.hpp"
#include "rpc/wbc/contact.hpp"

namespace rpc::controller {

class ReactionForceManager {
 public:
  ReactionForceManager(MaxNormalForceManager& force, double ramp) : force_(force), ramp_(std::max(ramp, 1e-6)) {
    zero_.setZero(force_.contact().dim());
    desired_.setZero(force_.contact().dim());
  }

  /// Swing from t: contact inactive, no force, max normal force 0.
  void lift_off(double t) {
    force_.ramp(t, 1e-6, 0.0, 0.0);
    force_.contact().set_active(false);
    force_.contact().set_desired_force(zero_);
    ramping_down_ = false;
  }
  /// Touchdown at t: contact active, max normal force ramps up from 0.
  void touch_down(double t) {
    force_.contact().set_active(true);
    force_.ramp(t, ramp_, 0.0, force_.full());
    t_touchdown_ = t;
    ramping_down_ = false;
  }
  /// In stance: `f` = the MPC's wrench [f; m] (world; point contacts use f); `time_to_liftoff`
  /// (infinity: none scheduled).
  void update(double t, const Eigen::Matrix<double, 6, 1>& f, double time_to_liftoff) {
    if (!force_.contact().active()) return;
    if (time_to_liftoff < ramp_ && !ramping_down_) {
      force_.ramp(t, std::max(time_to_liftoff, 1e-6), force_.contact().max_normal_force(), 0.0);
      ramping_down_ = true;
    } else if (time_to_liftoff >= ramp_ && ramping_down_) {  // the lift-off was cancelled (stop)
      force_.ramp(t, ramp_, force_.contact().max_normal_force(), force_.full());
      ramping_down_ = false;
    }
    // scale of the ramps at t (the force manager applies its ramp after the states)
    const double up = std::clamp((t - t_touchdown_) / ramp_, 0.0, 1.0);
    const double down = std::clamp(time_to_liftoff / ramp_, 0.0, 1.0);
    const double s = std::min(up, down);
    desired_.setZero();
    desired_ = s * f.head(desired_.size());
    force_.contact().set_desired_force(desired_);
  }
  /// Back to balancing: active, full load, no desired force.
  void release(double t, double ramp) {
    force_.contact().set_active(true);
    force_.contact().set_desired_force(zero_);
    force_.ramp_to_full(t, ramp);
    ramping_down_ = false;
  }
  static constexpr double kNoLiftOff = std::numeric_limits<double>::infinity();

 private:
  MaxNormalForceManager& force_;
  double ramp_;
  double t_touchdown_ = -1e9;
  bool ramping_down_ = false;
  Eigen::VectorXd zero_, desired_;
};

}  // namespace rpc::controller
