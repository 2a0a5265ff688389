// Static description of one motor on a CAN bus and of the joint it drives. Plain data; loaded
// from YAML by loadBridgeConfig() (see bridge_config_loader.hpp) and validated there.
#pragma once

#include <cstdint>
#include <string>

#include "rpc/can/mit_protocol.hpp"

namespace rpc::can {

/// Joint-side safety limits (rad, rad/s, N·m).
struct JointLimits {
  double q_min = -3.14159265358979;  ///< rad, command clamp; fault beyond q_min - margin
  double q_max = 3.14159265358979;   ///< rad, command clamp; fault beyond q_max + margin
  double qd_max = 30.0;              ///< rad/s, |qd_des| clamp and |qd| fault threshold
  double tau_max = 50.0;             ///< N·m, |tau_ff| clamp
};

struct MotorConfig {
  std::string joint;         ///< joint name (URDF)
  std::string bus;           ///< CAN interface / transport name, e.g. "can0"
  std::uint32_t can_id = 1;  ///< 1..127 (11-bit id, also the reply's data[0])
  MotorRanges ranges;        ///< motor-side encoding ranges
  int direction = 1;         ///< +1 or -1
  double offset = 0.0;       ///< rad, motor side (multi-turn frame), motor position at q_joint = 0
  double gear_ratio = 1.0;   ///< motor turns per joint turn, > 0
  double torque_per_reply_unit = 1.0;  ///< N·m (motor side) per unit of the reply current field
  JointLimits limits;
  double damping_kd = 1.0;  ///< joint side N·m·s/rad used in damping mode
};

}  // namespace rpc::can
