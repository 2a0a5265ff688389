// SwingFootManager: the end-effector manager of one foot. While the foot
// swings, its LinkPos/LinkOri tasks (world frame, sole frame of the contact)
// follow
//   p(t) = p0 + (p1 - p0) m(s) + e_z h b(s),   s = (t - t0) / (t1 - t0),
//   m(s) = 10 s^3 - 15 s^4 + 6 s^5 (minimum jerk, rest to rest),
//   b(s) = 16 s^2 (1 - s)^2         (apex h at s = 1/2, zero end slopes),
// with analytic velocity and acceleration, and a HermiteQuaternionCurve from
// the lift-off orientation to the footstep's (zero end angular velocities).
// p0, q0: the sole pose at lift-off; p1, q1: the planned footstep. The apex clears the higher of
// the two heights by h (the bump is h + |z1 - z0| / 2 over the straight line).
// Late contact (terrain lower than planned): past t1, search() lets the target keep descending at
// `search_speed` down to `max_search_depth` below the footstep, until touch_down().
// Outside swings the foot tasks are disabled and the contact is active; during
// a swing the contact is inactive (the WBC drops its rows' forces to zero).
// Task-weight ramps (the IHWBC's implicit hierarchy at contact switches, TaskWeightManager): at
// lift-off the foot tasks' weights ramp from kMinWeightScale x nominal to nominal over
// `weight_ramp`; at touchdown the contact is on at once and the tasks, holding the footstep, ramp
// back down over `weight_ramp` before they are disabled (update() must keep being called); they hold
// the sole pose measured at touchdown (an early contact is not pushed down to the footstep). The
// nominal weights are the tasks' weights at lift-off (a GAINS change during a swing is overridden
// until the ramp-down ends, then the nominal weight is restored). WBIC ignores weights.
// Real-time safety: lift_off(), update(), touch_down() do not allocate.
#pragma once

#include <Eigen/Geometry>

#include "rpc/controller/task_weight_manager.hpp"
#include "rpc/interp/hermite_quaternion_curve.hpp"
#include "rpc/interp/min_jerk_curve_vec.hpp"
#include "rpc/model/robot_system.hpp"
#include "rpc/planning/footstep.hpp"
#include "rpc/wbc/contact.hpp"
#include "rpc/wbc/task.hpp"

namespace rpc::controller {

class SwingFootManager {
 public:
  /// `frame`: tracked index of the sole (contact) frame in `robot`.
  SwingFootManager(const rpc::model::RobotSystem& robot, int frame, rpc::wbc::Task& pos,
                   rpc::wbc::Task& ori, rpc::wbc::Contact& contact, double weight_ramp = 0.0);
  static constexpr double kMinWeightScale = 0.01;

  /// Starts a swing over [t0, t1] to `target` with apex height h [m].
  void lift_off(double t0, double t1, const rpc::planning::Footstep& target, double h);
  /// Past the swing's end the target descends at `speed` [m/s] to `max_depth` [m] below the
  /// footstep (set once; 0 speed: no search).
  void set_search(double speed, double max_depth) {
    search_speed_ = speed;
    max_search_depth_ = max_depth;
  }
  /// True once a search has gone max_depth below the footstep (or there is no search) at t >= t1.
  bool search_exhausted(double t) const {
    return t >= t1_ && (search_speed_ <= 0.0 || search_speed_ * (t - t1_) >= max_search_depth_);
  }
  void update(double t);
  /// Ends the swing at t: contact on; the tasks hold the footstep while their weights ramp down,
  /// then they are off.
  void touch_down(double t);
  /// Current sole height above the target footstep, m.
  double height_above_target() const;
  /// Current sole pose (world).
  Eigen::Vector3d sole_position() const { return robot_.frame_pose(frame_).p; }
  Eigen::Quaterniond sole_orientation() const {
    return Eigen::Quaterniond(robot_.frame_pose(frame_).R);
  }
  const rpc::planning::Footstep& target() const { return target_; }
  bool swinging() const { return swinging_; }
  double swing_start() const { return t0_; }
  double swing_end() const { return t1_; }

 private:
  const rpc::model::RobotSystem& robot_;
  int frame_;
  rpc::wbc::Task& pos_;
  rpc::wbc::Task& ori_;
  rpc::wbc::Contact& contact_;
  rpc::interp::MinJerkCurveVec<3> line_;
  rpc::interp::HermiteQuaternionCurve ori_curve_;
  rpc::planning::Footstep target_;
  double t0_ = 0.0, t1_ = 1.0, h_ = 0.0;
  double search_speed_ = 0.0, max_search_depth_ = 0.0;
  bool swinging_ = false, landing_ = false;
  double weight_ramp_ = 0.0, t_landed_ = 0.0;
  TaskWeightManager pos_weight_, ori_weight_;
};

}  // namespace rpc::controller
