// InterruptHandler: operator commands (OPERATOR channel) -> state machine
// transitions. Every command gets an answer (accepted, reason) that the
// controller echoes in CONTROLLER_STATUS with the command id:
//   sway -> locomotion Swaying;  balance -> locomotion Balance;
//   gripper-open / gripper-close -> the gripper joint target;
//   posture-<name> -> manipulation Posture, the joints of manipulation.postures.<name> move there;
//   release-fixture, estop, estop-release -> accepted, acted on by the bridges;
//   walk-forward, walk-backward, strafe-left, strafe-right, turn-left, turn-right,
//   step-in-place -> WalkingCoordinator::request (accepted in Balance only: the
//     process publishes the PLAN_REQUEST, the plan starts the walking states);
//   mpc-start -> locomotion MPCLocomotion (from Balance; needs the config's `mpc:` section);
//   mpc-stop (and balance while in MPCLocomotion) -> feet down, stand, back to Balance;
//   mpc-velocity [vx, vy, yaw_rate] -> the MPC's velocity target (heading frame; clamped to
//     mpc.velocity.max, ramped at mpc.velocity.accel); mpc-vx-up/-down, mpc-vy-up/-down,
//     mpc-yaw-up/-down [dvx, dvy, dyaw] (the console's w/s/a/d/q/e) -> added to the target;
//   anything else -> refused as unknown.
// Real-time safety: handle() does not allocate (reasons are string literals).
#pragma once

#include <string>

namespace rpc::controller {

class ControlArchitecture;

class InterruptHandler {
 public:
  explicit InterruptHandler(ControlArchitecture& arch) : arch_(arch) {}
  /// Returns true when accepted; `reason` is set either way.
  bool handle(const std::string& command, double now, const char** reason) {
    return handle(command, nullptr, 0, now, reason);
  }
  /// With the command's values (OPERATOR values[num_values]).
  bool handle(const std::string& command, const double* values, int num_values, double now, const char** reason);

 private:
  ControlArchitecture& arch_;
};

}  // namespace rpc::controller
