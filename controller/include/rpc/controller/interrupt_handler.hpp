// InterruptHandler: operator commands (OPERATOR channel) -> state machine
// transitions. Every command gets an answer (accepted, reason) that the
// controller echoes in CONTROLLER_STATUS with the command id:
//   sway -> locomotion Swaying;  balance -> locomotion Balance;
//   gripper-open / gripper-close -> the gripper joint target;
//   release-fixture, estop, estop-release -> accepted, acted on by the bridges;
//   walk-forward, walk-backward, strafe-left, strafe-right, turn-left, turn-right,
//   step-in-place -> WalkingCoordinator::request (accepted in Balance only: the
//     process publishes the PLAN_REQUEST, the plan starts the walking states);
//   MPC commands -> refused (not available yet);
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
  bool handle(const std::string& command, double now, const char** reason);

 private:
  ControlArchitecture& arch_;
};

}  // namespace rpc::controller
