// BridgeSettings of a bridge process: the policy's numbers from the robot file's `safety:`
// section (the same for the simulator and the hardware: swapping bridges changes nothing), and
// the process's own `bridge:` section of its config:
//
//   bridge:
//     mode: lockstep            # lockstep | realtime
//     lockstep_timeout: 2.0     # [s wall] wait for JOINT_COMMAND(k), then tick anyway
//     max_rtf: 0                # lockstep at most this x real time (0: unlimited; --max-rtf)
//
// Errors name the file and the key. See bridge_policy.hpp for what each number does.
#pragma once

#include "rpc/bridge/bridge_policy.hpp"
#include "rpc/config/config.hpp"
#include "rpc/robot/robot_description.hpp"

namespace rpc::bridge {

BridgeSettings load_bridge_settings(const rpc::config::Config& cfg, const rpc::robot::RobotDescription& robot);
JointLimits limits_of(const rpc::robot::RobotDescription& robot);

}  // namespace rpc::bridge
