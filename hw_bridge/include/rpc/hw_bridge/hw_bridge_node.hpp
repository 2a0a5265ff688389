// HwBridgeNode: hw_bridge. The one bridge core (rpc::bridge::BridgeNode: servo loop, policy,
// SENSORS, ESTOP, ROBOT_DESCRIPTION) over the motor bus (HwDevice), plus the hardware's own inputs:
// the IMU (imu_t on imu.channel) and the foot force/torque sensors (a sensors_t on
// foot_force.channel of which num_feet / foot_wrench are used), stamped with the bridge's robot
// time. Robot time is the monotonic clock in real time and (k - 1) servo_dt in lockstep.
// Start-up: enter motor mode on every motor (a motor silent for startup_timeout fails the start,
// exit 1, naming it), then wait up to startup_timeout for a first IMU sample. SIGINT / SIGTERM /
// SIGHUP: leave the loop, exit motor mode on every motor, exit 0.
//   hw_bridge --config config/hw/<robot>.yaml [--mode lockstep|realtime] [--udp-port-base N]
#pragma once

#include <memory>

#include "rpc/bridge/bridge_node.hpp"
#include "rpc/hw_bridge/hw_config.hpp"
#include "rpc/hw_bridge/hw_device.hpp"
#include "rpc/imu_t.hpp"
#include "rpc/sensors_t.hpp"

namespace rpc::hw_bridge {

class HwBridgeNode final : public rpc::bridge::BridgeNode {
 public:
  HwBridgeNode(rpc::node::NodeContext& ctx, const HwBridgeConfig& cfg);
  /// Over a given device (tests: an HwDevice on a LoopbackCanBus).
  HwBridgeNode(rpc::node::NodeContext& ctx, const HwBridgeConfig& cfg, std::unique_ptr<HwDevice> device);
  /// From the command line (see above).
  static std::unique_ptr<rpc::node::Node> make(rpc::node::NodeContext& ctx);
  void start() override;
  /// Also forwards a SIGINT / SIGTERM / SIGHUP that the device's ExitMotorModeOnSignal caught to
  /// the process's stop request (one way to stop: leave the loop, exit motor mode, exit 0).
  void poll(int64_t now_mono_us) override;
  HwDevice& hw() { return static_cast<HwDevice&>(device()); }

 private:
  void after_publish(bool repeat) override;
  int64_t robot_now() const;

  HwBridgeConfig cfg_;
  Eigen::Matrix<double, 6, Eigen::Dynamic> feet_;
  bool last_stale_ = false;
};

}  // namespace rpc::hw_bridge
