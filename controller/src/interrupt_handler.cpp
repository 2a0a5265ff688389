#include "rpc/controller/interrupt_handler.hpp"

#include "rpc/controller/control_architecture.hpp"
#include "rpc/planning/walk_command.hpp"

namespace rpc::controller {

bool InterruptHandler::handle(const std::string& c, const double* values, int n, double now, const char** reason) {
  *reason = "";
  MpcCoordinator* mpc = arch_.mpc();
  const bool in_mpc = mpc != nullptr && arch_.locomotion().current_name() == "MPCLocomotion";
  if (c == "sway") return arch_.locomotion().request("Swaying", reason);
  if (c == "balance" && in_mpc) {
    mpc->request_stop();
    *reason = "MPC stop: feet down, then Balance";
    return true;
  }
  if (c == "balance") return arch_.locomotion().request("Balance", reason);
  if (c == "gripper-open" || c == "gripper-close") {
    if (!arch_.set_gripper(c == "gripper-close", now)) {
      *reason = "this robot has no gripper joint";
      return false;
    }
    return true;
  }
  if (c.rfind("posture-", 0) == 0) return arch_.request_posture(c, 8, now, reason);
  if (c == "release-fixture" || c == "estop" || c == "estop-release") {
    *reason = "handled by the bridge";
    return true;
  }
  if (c.rfind("walk-v", 0) == 0 || c.rfind("walk-yaw-", 0) == 0) {  // walk-vx-up ... walk-yaw-down
    if (arch_.walking() == nullptr) {
      *reason = "this robot's controller config has no walking section";
      return false;
    }
    if (c == "walk-vx-up" || c == "walk-vx-down" || c == "walk-vy-up" || c == "walk-vy-down" || c == "walk-yaw-up" ||
        c == "walk-yaw-down") {
      return arch_.walking()->set_velocity(values, n, now, reason, true);
    }
  }
  rpc::planning::WalkCommand walk;
  if (rpc::planning::parse_walk_command(c.c_str(), walk)) {
    if (arch_.walking() == nullptr) {
      *reason = "this robot's controller config has no walking section";
      return false;
    }
    if (walk == rpc::planning::WalkCommand::Velocity) return arch_.walking()->set_velocity(values, n, now, reason);
    if (walk == rpc::planning::WalkCommand::Stop) return arch_.walking()->stop(reason);
    return arch_.walking()->request(walk, now, reason);
  }
  if (c.rfind("mpc-", 0) == 0) {
    if (mpc == nullptr) {
      *reason = "this robot's controller config has no mpc section";
      return false;
    }
    if (c == "mpc-start") {
      if (in_mpc) {
        *reason = "MPC locomotion is already running";
        return false;
      }
      return arch_.locomotion().request("MPCLocomotion", reason);
    }
    if (c == "mpc-stop") {
      if (!in_mpc || !mpc->running()) {
        *reason = "MPC locomotion is not running";
        return false;
      }
      mpc->request_stop();
      return true;
    }
    if (c == "mpc-velocity") return mpc->set_velocity(values, n, false, reason);
    if (c == "mpc-vx-up" || c == "mpc-vx-down" || c == "mpc-vy-up" || c == "mpc-vy-down" || c == "mpc-yaw-up" ||
        c == "mpc-yaw-down") {
      return mpc->set_velocity(values, n, true, reason);
    }
  }
  *reason = "unknown command";
  return false;
}

}  // namespace rpc::controller
