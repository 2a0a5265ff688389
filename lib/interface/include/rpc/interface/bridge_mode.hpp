// BridgeMode: what a bridge applies to the joints this tick. One enum for both bridges (the
// policy is rpc::bridge::BridgePolicy); the values are those of SENSORS.bridge_mode.
#pragma once

#include <cstdint>

namespace rpc::interface {

enum class BridgeMode : int8_t {
  kNormal = 0,   ///< the controller's command (joint impedance)
  kDamping = 1,  ///< joint damping: no command yet, commands lost beyond the hold, or commanded
  kEstop = 2,    ///< e-stop latched: joint damping until released and a fresh command arrives
  kFixture = 3,  ///< (simulation) the base is held by the virtual fixture
  kFault = 4,    ///< a device fault is latched (hardware: silent motor, limit, IMU): damping
  kHold = 5,     ///< commands lost: the last valid command's positions held, for the grace period
};

/// "normal", "damping", "e-stop", "fixture", "fault", "hold".
const char* to_string(BridgeMode m);
/// False for a value outside the enum (a wire value is checked before use).
bool valid_bridge_mode(int8_t v);

}  // namespace rpc::interface
