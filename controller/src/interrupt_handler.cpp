#include "rpc/controller/interrupt_handler.hpp"

#include "rpc/controller/control_architecture.hpp"
#include "rpc/planning/walk_command.hpp"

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
  rpc::planning::WalkCommand walk;
  if (rpc::planning::parse_walk_command(c.c_str(), walk)) {
    if (arch_.walking() == nullptr) {
      *reason = "this robot's controller config has no walking section";
      return false;
    }
    return arch_.walking()->request(walk, now, reason);
  }
  if (c.rfind("mpc-", 0) == 0) {
    *reason = "MPC locomotion is not available yet";
    return false;
  }
  *reason = "unknown command";
  return false;
}

}  // namespace rpc::controller
