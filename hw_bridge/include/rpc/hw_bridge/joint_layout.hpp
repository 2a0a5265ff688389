// JointLayout: how the robot's joints (rpc::model order = the URDF's, exactly sim_bridge's SENSORS
// / JOINT_COMMAND order) map onto the motors of a BridgeConfig (cfg.motors order).
//
// Rules, checked at start-up (ConfigError "<file>: <key>: <what>"):
//  - every actuated joint (URDF effort limit > 0) is driven by exactly one motor;
//  - every passive joint (effort limit 0, e.g. the rolling knee's proximal joint) is NOT a motor
//    and is the slave of a coupling of the robot (q = ratio q_master + offset: a URDF <mimic> or
//    robot.yaml `couplings`); it reads q = ratio q_driver + offset, qd = ratio qd_driver, tau = 0
//    (the constraint the mechanism, and the simulator, enforce);
//  - every motor names a joint of the URDF;
//  - a motor's joint-side limits stay within the URDF: limits.q inside [lower, upper],
//    limits.tau <= effort; and its encoding ranges can express them: t range * gear >= limits.tau
//    (so a commanded torque is not silently cut by the packer).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "rpc/can/bridge_config.hpp"
#include "rpc/model/model.hpp"

namespace rpc::hw_bridge {

struct JointLayout {
  std::vector<std::string> joint_names;  ///< model order
  std::vector<int> motor_of_joint;       ///< motor index, -1 for a passive joint
  std::vector<int> driver_of_joint;      ///< passive joint: its driver's joint index, else -1
  std::vector<double> coupling_ratio;    ///< passive joint: q = ratio q_driver + offset
  std::vector<double> coupling_offset;
  std::vector<int> joint_of_motor;       ///< joint index per motor
  std::vector<double> effort_limit;      ///< URDF, per joint
  int num_joints() const { return static_cast<int>(joint_names.size()); }
};

/// Throws rpc::config::ConfigError naming `file` when a rule above is broken.
JointLayout build_joint_layout(const rpc::model::Model& model, const rpc::can::BridgeConfig& can,
                               const std::vector<rpc::model::JointCoupling>& coupled,
                               const std::string& file);

}  // namespace rpc::hw_bridge
