// Configuration of a MotorBus: buses, motors and safety parameters. Plain data, validated by
// loadBridgeConfig()/parseBridgeConfig() (bridge_config_loader.hpp) and again by MotorBus.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rpc/can/motor_config.hpp"

namespace rpc::can {

/// One CAN bus (interface) the bridge talks on.
struct BusConfig {
  std::string name;                ///< e.g. "can0" (also the key MotorConfig::bus refers to)
  std::uint32_t reply_can_id = 0;  ///< CAN id motors use for replies (MIT drivers: master id 0)
  int reply_length = 8;            ///< 6 or 8: the reply form the motors on this bus send
};

/// Safety and timing parameters (seconds unless stated).
struct SafetyConfig {
  double servo_dt = 0.001;           ///< s, nominal tick period
  int max_missed_replies = 3;        ///< consecutive ticks without a reply -> motor fault
  double command_timeout = 0.05;     ///< s, no valid joint command for this long -> damping
  double gain_ramp_time = 1.0;       ///< s, kp/kd/tau_ff ramp from damping to full at start-up
  double position_margin = 0.1;      ///< rad, measured q beyond limits by more than this -> fault
  bool fault_on_motor_error = true;  ///< nonzero error byte in an 8-byte reply -> fault
};

struct BridgeConfig {
  std::string source;  ///< file the config was loaded from (for messages)
  std::vector<BusConfig> buses;
  std::vector<MotorConfig> motors;
  SafetyConfig safety;
};

}  // namespace rpc::can
