// JointCommand: the controller's command to the joints for one servo tick (the paper's
// Interface "Command"; on the wire: JOINT_COMMAND, rpc::joint_command_t). The bridge applies the
// joint impedance  tau = tau_ff + kp (q_des - q) + kd (qd_des - qd)  per joint (rpc::model order,
// every joint; passive joints get zeros), or joint damping when `damping` asks for it.
// utime / seq are those of the SENSORS tick the command answers.
#pragma once

#include <cstdint>

#include "rpc/interface/joint_targets.hpp"

namespace rpc::interface {

/// The impedance targets (JointTargets: q_des, qd_des, kp, kd, tau_ff) with the tick they answer.
struct JointCommand : JointTargets {
  int64_t utime = 0;
  int64_t seq = 0;
  bool damping = false;
};

}  // namespace rpc::interface
