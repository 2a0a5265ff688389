// BridgeDevice: what a bridge drives. The simulator (lib/sim physics, sim_bridge) and the motor
// bus (lib/can, hw_bridge) are the two devices; BridgeNode (bridge_node.hpp) and BridgePolicy
// (bridge_policy.hpp) are the one bridge core above both.
// Per servo tick the node calls, in order: read(sensors) (published as SENSORS k), then, once
// the tick is due, step(targets) with the policy's targets, which advances the device to the
// state of tick k + 1.
// Real-time safety: read() and step() must not allocate (sizes are fixed at construction).
#pragma once

#include <string>

#include "rpc/bridge/bridge_policy.hpp"
#include "rpc/interface/sensor_data.hpp"

namespace rpc::bridge {

class BridgeDevice {
 public:
  virtual ~BridgeDevice() = default;
  /// "mujoco", "ode", "can".
  virtual const char* kind() const = 0;
  /// Brings the device up (hardware: motor mode on every motor). False with `error` set when it
  /// cannot: the bridge exits without moving anything.
  virtual bool start(std::string* error) {
    (void)error;
    return true;
  }
  /// Sensors of the current state (q, qd, tau, IMU, feet); utime, seq and bridge_mode are the
  /// node's.
  virtual void read(rpc::interface::SensorData& out) = 0;
  /// Applies `targets` for one servo tick at robot time `now_utime` and advances to the next.
  virtual void step(const JointTargets& targets, int64_t now_utime) = 0;
  /// A latched device fault the policy must answer with damping.
  virtual bool fault() const { return false; }
  /// What is wrong (allocates: call it on a change only); "" when healthy.
  virtual std::string describe_fault() const { return ""; }
  /// The bridge's e-stop, for a device with one of its own (the motor bus).
  virtual void set_estop(bool engaged) { (void)engaged; }
  /// A mode the device reports instead of kNormal (the simulator's virtual fixture).
  virtual bool reports_fixture() const { return false; }
  /// Leaves the device safe (hardware: exit motor mode). Idempotent.
  virtual void stop() {}
  /// True when the actuators outlive the process (motors): the bridge then damps them for
  /// shutdown_damping_s, paced by the wall clock, before stop(). A simulator stops with its
  /// process.
  virtual bool actuators_outlive_process() const { return false; }
};

}  // namespace rpc::bridge
