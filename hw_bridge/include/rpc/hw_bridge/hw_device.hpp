// HwDevice: the motor bus (lib/can MotorBus over SocketCAN or UDP transports) as a bridge device,
// translating between the robot's joint space (rpc::model order, every joint incl. passive ones,
// exactly sim_bridge's SENSORS / JOINT_COMMAND layout) and the motors.
//
// step(targets, now): one CAN command frame per motor (the policy's joint impedance mapped through
//   each motor's gear / direction / offset; MotorBus clamps to the motor limits and keeps its own
//   device-level safety: silent motors, measured limits, motor error codes, NaN), then waits up
//   to reply_wait for this tick's replies.
// read(): joint state from the replies just collected (passive joints read their driver, tau 0);
//   IMU fields from the newest imu_t (source lcm) or identity / zero rate / +g on z (source none);
//   foot wrenches from the newest foot force message, zeros when stale or absent.
// fault(): a latched MotorBus fault, or an IMU older than imu.timeout of ROBOT time with
//   stale_action fault (arrival stamped with the bridge's robot time, so a stalled lockstep
//   controller is not mistaken for a dead IMU). The policy answers a fault with damping, and
//   MotorBus damps every motor on its own as well.
// E-stop: forwarded to MotorBus (latched fault); a release clears it when it was the only fault.
// Crash signals: exit-motor-mode is sent from the signal handler (ExitMotorModeOnSignal).
// Real-time safety: step(), read(), on_imu(), on_foot_wrench() do not allocate.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rpc/bridge/bridge_device.hpp"
#include "rpc/can/exit_motor_mode_on_signal.hpp"
#include "rpc/can/motor_bus.hpp"
#include "rpc/hw_bridge/hw_config.hpp"
#include "rpc/hw_bridge/joint_layout.hpp"

namespace rpc::hw_bridge {

struct ImuSample {
  Eigen::Quaterniond quat_WI = Eigen::Quaterniond::Identity();
  Eigen::Vector3d gyro_I = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_I = Eigen::Vector3d::Zero();
};

class HwDevice final : public rpc::bridge::BridgeDevice {
 public:
  bool actuators_outlive_process() const override { return true; }
  /// Opens the transports of cfg (throws rpc::can::CanError naming the interface).
  explicit HwDevice(const HwBridgeConfig& cfg);
  /// Over transports the caller owns (tests: a LoopbackCanBus), one per cfg.can.buses entry.
  HwDevice(const HwBridgeConfig& cfg, const std::vector<rpc::can::CanTransport*>& borrowed);
  ~HwDevice() override;

  const char* kind() const override { return "can"; }
  bool start(std::string* error) override;
  void read(rpc::interface::SensorData& out) override;
  void step(const rpc::interface::JointTargets& targets, int64_t now_utime) override;
  bool fault() const override;
  std::string describe_fault() const override;
  void set_estop(bool engaged) override;
  void stop() override { bus_->stop(); }

  /// A new IMU sample (false: not finite, ignored).
  bool on_imu(const ImuSample& s, int64_t robot_now_us);
  /// Foot wrenches, sole frame, one column per foot (false: wrong count or not finite, ignored).
  bool on_foot_wrench(const Eigen::Matrix<double, 6, Eigen::Dynamic>& w, int64_t robot_now_us);

  rpc::can::MotorBus& bus() { return *bus_; }
  const JointLayout& layout() const { return layout_; }
  bool imu_received() const { return imu_us_ >= 0; }
  bool imu_stale() const { return imu_stale_; }
  bool foot_force_stale() const { return foot_stale_; }
  /// Motors that never answered enter-motor-mode ("joint2 (can0 id 2), ...").
  std::string missing_motors() const;

 private:
  void check_imu(int64_t now_us);
  void check_foot_force(int64_t now_us);

  HwBridgeConfig cfg_;
  std::vector<std::unique_ptr<rpc::can::CanTransport>> transports_;
  JointLayout layout_;
  std::unique_ptr<rpc::can::MotorBus> bus_;
  std::unique_ptr<rpc::can::ExitMotorModeOnSignal> guard_;
  std::vector<rpc::can::JointCommand> cmd_;  // per motor
  ImuSample imu_;
  int64_t imu_us_ = -1;
  bool imu_stale_ = false;
  bool imu_fault_ = false;
  bool estop_ = false;
  Eigen::Matrix<double, 6, Eigen::Dynamic> foot_wrench_;
  int64_t foot_us_ = -1;
  bool foot_stale_ = false;
};

}  // namespace rpc::hw_bridge
