// YAML loader for BridgeConfig, on the tree's one config loader (rpc::config::Config). Errors throw
// rpc::config::ConfigError whose message names the file and the key path, e.g.
// "config/hw/arm.yaml: motors[3].can_id: missing". Never used in the control loop.
//
// Schema (defaults in parentheses; times in s, angles in rad):
//   safety:                      # optional block
//     servo_dt: 0.001            max_missed_replies: 3       command_timeout: 0.05
//     gain_ramp_time: 1.0        position_margin: 0.1        fault_on_motor_error: true
//   buses:                       # required, non-empty
//     - name: can0               # required, unique
//       reply_can_id: 0          # (0)
//       reply_length: 8          # (8) 6 or 8
//   motor_defaults:              # optional; any motor key below, used when a motor omits it
//   motors:                      # required, non-empty
//     - joint: knee              # required, unique
//       bus: can0                # required, must name a bus
//       can_id: 3                # required, 1..127, unique per bus
//       direction: 1             # (1) +1/-1
//       offset: 0.0              # (0) motor rad
//       gear_ratio: 9.33         # (1) > 0
//       torque_per_reply_unit: 1 # (1)
//       damping_kd: 1.0          # (1) joint side N·m·s/rad
//       ranges: {p: [-12.5, 12.5], v: [-50, 50], kp_max: 500, kd_max: 5, t: [-18, 18],
//                i: [-18, 18]}   # (the MotorRanges defaults; i defaults to t)
//       limits: {q: [-1.5, 1.5], qd: 30, tau: 50}   # joint side
#pragma once

#include <string>

#include "rpc/can/bridge_config.hpp"
#include "rpc/config/config.hpp"

namespace rpc::can {

using rpc::config::ConfigError;

/// Loads and validates a bridge config file. Throws ConfigError.
BridgeConfig loadBridgeConfig(const std::string& path);
/// Reads the schema above from a loaded map (other keys are the caller's). Throws ConfigError.
BridgeConfig parseBridgeConfig(const rpc::config::Config& root);

}  // namespace rpc::can
