#include "rpc/controller/interrupt_handler.hpp"

#include "rpc/controller/control_architecture.hpp"

namespace rpc::controller {

bool InterruptHandler::handle(const std::string& c, double now, const char** reason) {
  *reason = "";
  if (c == "sway") return arch_.locomotion().request("Swaying", reason);
  if (c == "balance") return arch_.locomotion().request("Balance", reason);
  if (c == "gripper-open" || c == "gripper-close") {
    if (!arch_.set_gripper(c == "gripper-close", now)) {
      *reason = "this robot has no gripper joint";
      return false;
    }
    return true;
  }
  if (c == "release-fixture" || c == "estop" || c == "estop-release") {
    *reason = "handled by the bridge";
    return true;
  }
  if (c == "walk-forward" || c == "walk-backward" || c == "strafe-left" || c == "strafe-right" ||
      c == "turn-left" || c == "turn-right" || c == "step-in-place") {
    *reason = "walking needs the DCM planner, which this controller is not connected to yet";
    return false;
  }
  if (c.rfind("mpc-", 0) == 0) {
    *reason = "MPC locomotion is not available yet";
    return false;
  }
  *reason = "unknown command";
  return false;
}

}  // namespace rpc::controller
