// Swing-foot trajectory from lift-off to touchdown (world frame).
//   xy: minimum-jerk (rpc::interp::MinJerkCurveVec<2>) from the lift-off point at rest to the
//       target at rest, on [t0, t1];
//   z:  two minimum-jerk pieces meeting at the apex z_apex = max(z_0, z_target) + apex_height
//       at t_mid = (t0 + t1) / 2: up from z_0 with the lift-off speed (upwards) to the apex at
//       rest, down to z_target arriving with the touchdown speed (downwards); accelerations
//       zero at the ends and the apex.
// retarget(t, target) replans from the state at t (position, velocity and acceleration stay
// continuous): xy from its current state to the new target, z's descending piece to the new
// touchdown height (from the current z state once past the apex). Used as the Raibert target
// moves during the swing.
// Late touchdown: after t1 the foot keeps descending at search_speed, at most
// max_search_depth below the target (then it holds), so a foot that has not found the
// ground keeps looking for it.
// Real-time: start(), retarget() and evaluate() do not allocate and never throw (an interval
// shorter than 1 ms is refused with false).
#pragma once

#include <Eigen/Core>

#include "rpc/interp/min_jerk_curve.hpp"
#include "rpc/interp/min_jerk_curve_vec.hpp"

namespace rpc::mpc {

struct SwingConfig {
  double apex_height = 0.08;       ///< above the higher of lift-off and touchdown [m] (> 0)
  double liftoff_speed = 0.0;      ///< upward speed at lift-off [m/s] (>= 0)
  double touchdown_speed = 0.0;    ///< downward speed at touchdown [m/s] (>= 0)
  double search_speed = 0.3;       ///< descent speed after t1 (late touchdown) [m/s] (>= 0)
  double max_search_depth = 0.05;  ///< [m] (>= 0)
  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

class SwingTrajectory {
 public:
  static constexpr double kMinDuration = 1e-3;

  SwingTrajectory() = default;
  explicit SwingTrajectory(const SwingConfig& config) : config_(config) {}
  void set_config(const SwingConfig& config) { config_ = config; }

  /// Starts a swing; false (and nothing changes) when t1 - t0 < kMinDuration.
  bool start(double t0, double t1, const Eigen::Vector3d& p0, const Eigen::Vector3d& target);
  /// Moves the target; false (and nothing changes) when t is not before t1 - kMinDuration.
  bool retarget(double t, const Eigen::Vector3d& target);

  void evaluate(double t, Eigen::Vector3d& p, Eigen::Vector3d& v, Eigen::Vector3d& a) const;
  Eigen::Vector3d position(double t) const;

  double t0() const { return t0_; }
  double t1() const { return t1_; }
  double apex_height_z() const { return z_apex_; }
  const Eigen::Vector3d& target() const { return target_; }
  bool active() const { return active_; }

 private:
  SwingConfig config_;
  rpc::interp::MinJerkCurveVec<2> xy_;
  rpc::interp::MinJerkCurve up_, down_;
  double t0_ = 0.0, t_mid_ = 0.5, t1_ = 1.0, z_apex_ = 0.0;
  Eigen::Vector3d target_ = Eigen::Vector3d::Zero();
  bool active_ = false;
};

}  // namespace rpc::mpc
