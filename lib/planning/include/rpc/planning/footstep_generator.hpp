// Footstep sequences for the operator's walking commands on flat ground.
//
// Construction of a plan: the mid-feet frame M0 is the midpoint of the current left and
// right soles (height = mean height) with yaw = mean of the two sole yaws. Each footstep
// advances the body frame by one increment Delta = (dx, dy, dyaw), expressed in the current
// frame: M_i = M_{i-1} (+) Delta, and places the swing foot at its nominal offset
// (0, +w/2) (left) or (0, -w/2) (right) in M_i, with the yaw of M_i. Feet alternate.
// After num_steps increments a closing step brings the trailing foot beside the other in
// M_n, so a plan has num_steps + 1 footsteps and ends with the feet side by side, the body
// displaced by num_steps * Delta. In-place stepping (Delta = 0) has no closing step:
// num_steps footsteps, each putting a foot back at its nominal place in M0.
//
// Command -> Delta and first swing foot:
//   Forward (L, 0, 0) and Backward (-L, 0, 0): the foot that lags behind along the
//     walking direction swings first (right foot on a tie);
//   StrafeLeft (0, s, 0): left foot first; StrafeRight (0, -s, 0): right foot first
//     (the first step opens the stance, so the feet never cross: lateral gap >= w - s);
//   TurnLeft (0, 0, +a): left foot first; TurnRight (0, 0, -a): right foot first;
//   InPlace (0, 0, 0): right foot first.
// L = step_length, s = strafe_length, a = turn_angle, w = step_width.
// Output soles are yaw-only (flat ground); roll and pitch of the stance feet are dropped.
// Not real-time critical: generate() returning a vector allocates; the overload writing
// into `out` does not once out has capacity num_steps + 1.
#pragma once

#include <vector>

#include "rpc/planning/footstep.hpp"
#include "rpc/planning/footstep_config.hpp"
#include "rpc/planning/walk_command.hpp"

namespace rpc::planning {

class FootstepGenerator {
 public:
  /// Throws std::invalid_argument naming the offending FootstepConfig field.
  explicit FootstepGenerator(const FootstepConfig& config);

  std::vector<Footstep> generate(WalkCommand command, const Footstep& left_stance,
                                 const Footstep& right_stance) const;
  void generate(WalkCommand command, const Footstep& left_stance, const Footstep& right_stance,
                std::vector<Footstep>& out) const;

  /// The body increment per footstep of a discrete command (the table above); zero for
  /// InPlace, Velocity and Stop.
  void increment(WalkCommand command, double& dx, double& dy, double& dyaw) const;

  /// General form: `n` increments (dx, dy [m], dyaw [rad]) in the moving mid-feet frame,
  /// `first` swings first. Adds the closing step unless the increment is zero.
  void generate_increments(double dx, double dy, double dyaw, int n, FootSide first,
                           const Footstep& left_stance, const Footstep& right_stance,
                           std::vector<Footstep>& out) const;

  /// First swing foot the generator picks for `command` (see the table above).
  FootSide first_swing(WalkCommand command, const Footstep& left_stance,
                       const Footstep& right_stance) const;
  /// First swing foot for a general increment: the foot on the side of a lateral or turning
  /// increment (lateral first), else as Forward / Backward by the sign of dx.
  FootSide first_swing(double dx, double dy, double dyaw, const Footstep& left_stance,
                       const Footstep& right_stance) const;

  /// Continuing a walk (velocity-commanded replanning at each touchdown): the body frame M is
  /// the one `landed` (the foot that touched down last) was placed in, i.e. its sole pose minus
  /// its nominal lateral offset. The other foot swings first; `n` increments (dx, dy, dyaw) in
  /// the moving frame, then always a closing step putting the trailing foot beside the other
  /// (n = 0: only the closing step, which ends a walk with the feet together). n + 1 footsteps.
  /// `ground_normal` (world, unit; zero = flat): the footsteps lie on the plane through the landed
  /// sole with that normal, tilted with it (the terrain as the contacts estimate it).
  void generate_continuation(double dx, double dy, double dyaw, int n, const Footstep& landed,
                             const Eigen::Vector3d& ground_normal, std::vector<Footstep>& out) const;
  void generate_continuation(double dx, double dy, double dyaw, int n, const Footstep& landed,
                             std::vector<Footstep>& out) const;

  const FootstepConfig& config() const { return config_; }

 private:
  void generate_flat_continuation(double dx, double dy, double dyaw, int n, const Footstep& landed,
                                  std::vector<Footstep>& out) const;

  FootstepConfig config_;
};

}  // namespace rpc::planning
