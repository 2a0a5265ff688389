// hw_bridge configuration (config/hw/<robot>.yaml), validated at start-up.
//
// One file holds the process settings below AND the CAN layer's schema (safety, buses,
// motor_defaults, motors: see lib/can/include/rpc/can/bridge_config_loader.hpp), so the joint <->
// motor map has exactly one source. The robot file gives the URDF (joint names, order, limits),
// base, feet, couplings (passive joints read their driver), servo_dt and the bridge policy's
// numbers (safety:). Unknown keys are rejected; every error reads "<file>: <key.path>: <what>".
//
//   robot: arm
//   bridge: {mode: lockstep, lockstep_timeout: 2.0}   # rpc::bridge (see bridge_node.hpp)
//   reply_wait: 0.0005                   # [s wall] realtime: per tick, wait for this tick's replies
//   lockstep_reply_wait: 0.005           # [s wall] lockstep: the same (a silent motor costs this)
//   startup_timeout: 5.0                 # [s wall] every motor must answer enter-motor-mode
//   imu: {source: lcm, channel: IMU, timeout: 0.1, stale_action: flag}
//        # source: lcm (imu_t on `channel`) | none (identity, zero rates, +g on z: a fixed base)
//        # stale_action: fault (latched, every motor damping) | flag (PROCESS_STATUS degraded)
//   foot_force: {source: none, channel: FOOT_WRENCH, timeout: 0.1}
//        # source: none (SENSORS foot_wrench = zeros) | lcm: a foot force/torque sensor driver
//        # publishes a sensors_t on `channel` of which only num_feet and foot_wrench (sole frame,
//        # fx fy fz tx ty tz) are used (the emulator does); older than timeout -> zeros + flagged
//   transport: udp                       # udp | socketcan
//   socketcan: {can0: can0}              # bus name -> interface (default: the bus name)
//   udp: {host: 127.0.0.1, port_base: 47100}
//        # bus i: the bridge binds port_base + 2 i, the motors (emulator) port_base + 2 i + 1
//   safety: ... buses: ... motor_defaults: ... motors: ...   (rpc::can::BridgeConfig; its
//        # servo_dt is the robot's and its gain ramp is the bridge policy's)
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "rpc/bridge/bridge_policy.hpp"
#include "rpc/can/bridge_config.hpp"
#include "rpc/robot/robot_description.hpp"

namespace rpc::hw_bridge {

enum class ImuSource { kLcm, kNone };
enum class StaleAction { kFault, kFlag };

struct ImuConfig {
  ImuSource source = ImuSource::kLcm;
  std::string channel = "IMU";
  double timeout_s = 0.1;  ///< wall (monotonic) age beyond which the IMU is stale
  StaleAction stale_action = StaleAction::kFlag;
};

struct FootForceConfig {
  bool lcm = false;  ///< false: no force source, SENSORS foot_wrench stays zero
  std::string channel = "FOOT_WRENCH";
  double timeout_s = 0.1;
};

enum class TransportKind { kUdp, kSocketCan };

struct TransportConfig {
  TransportKind kind = TransportKind::kUdp;
  std::vector<std::string> interfaces;  ///< per bus (socketcan)
  std::string udp_host = "127.0.0.1";
  int udp_port_base = 47100;
  /// UDP port the bridge end of bus i binds (the motors' end is this + 1).
  std::uint16_t bridgePort(std::size_t bus) const {
    return static_cast<std::uint16_t>(udp_port_base + 2 * static_cast<int>(bus));
  }
  std::uint16_t motorPort(std::size_t bus) const {
    return static_cast<std::uint16_t>(bridgePort(bus) + 1);
  }
};

struct HwBridgeConfig {
  std::string file;
  rpc::robot::RobotDescription description;  ///< the robot file
  rpc::bridge::BridgeSettings bridge;        ///< policy numbers + bridge.mode / lockstep_timeout
  std::string robot;
  std::string urdf;
  bool floating_base = true;
  bool lockstep = true;
  double lockstep_timeout_s = 2.0;
  double reply_wait_s = 0.0005;
  double lockstep_reply_wait_s = 0.005;
  double startup_timeout_s = 5.0;
  int num_feet = 0;
  std::vector<std::string> foot_frames;
  std::vector<rpc::model::JointCoupling> coupled;  ///< the robot's couplings (RobotDescription)
  ImuConfig imu;
  FootForceConfig foot_force;
  TransportConfig transport;
  rpc::can::BridgeConfig can;  ///< buses, motors, safety (servo_dt lives in can.safety)
};

/// Loads and validates the file. Throws rpc::config::ConfigError naming file and key.
HwBridgeConfig load_hw_config(const std::string& path);

}  // namespace rpc::hw_bridge
