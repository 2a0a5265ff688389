// HwBridgeCore: everything hw_bridge does except talking LCM. Owns the MotorBus (lib/can) over
// borrowed transports and translates between the robot's joint space (rpc::model order, every
// joint incl. passive ones, exactly sim_bridge's SENSORS / JOINT_COMMAND layout) and the motors.
//
// Per servo tick (the process shell drives it, times in us):
//   core.tick(robot_now_us, reply_wait_us)
//       IMU staleness check, MotorBus::tick (drain replies, safety, one frame per motor),
//       then wait up to reply_wait_us for this tick's replies.
//   core.fill_sensors(msg, utime, seq)   state of the replies just collected
// Inputs between ticks: accept_command(JOINT_COMMAND), set_estop(ESTOP), on_imu(IMU).
//
// Safety beyond MotorBus (which does limits, silent motors, timeouts, ramp, NaN per motor):
//  - a JOINT_COMMAND with the wrong joint count or a NaN/Inf in ANY field (passive joints too) is
//    rejected and counted here; the previous valid command stays (MotorBus semantics).
//  - a command with mode MODE_DAMPING is sent as damping (kp 0, kd damping_kd, q_des = measured).
//  - ESTOP engaged -> MotorBus e-stop (latched fault, every motor damping). Releasing it clears the
//    latch only when the e-stop was the only fault; other faults need a restart of the bridge.
//  - IMU (source lcm) older than imu.timeout of ROBOT time (arrival stamped with the bridge's robot
//    time: the monotonic clock in real time, ticks in lockstep, so a stalled host or a slow
//    lockstep controller is not mistaken for a dead IMU): stale_action fault latches an
//    IMU fault that engages the bus e-stop input (every motor damping, MODE_FAULT); flag only
//    reports it (imu_stale(), PROCESS_STATUS degraded).
// bridge_mode in SENSORS: MODE_ESTOP (e-stop only), MODE_FAULT (any other latched fault),
// MODE_DAMPING (no/old/damping command), MODE_NORMAL (ramping or active).
// Passive joints read their driver's q and qd and tau 0. foot_wrench has cfg.num_feet rows: zeros
// without a force source (foot_force.source none), else the newest on_foot_wrench() rows; a source
// older than foot_force.timeout gives zeros and foot_force_stale() (flagged, not a fault). IMU
// fields: the newest imu_t (source lcm), or identity / zero rate / (0, 0, 9.81) specific force
// (source none: a world-fixed base). Real-time safety: tick(), accept_command() and fill_sensors()
// (once the message vectors have their size) do not allocate. describe_faults() allocates: call it
// on a change only.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rpc/can/motor_bus.hpp"
#include "rpc/hw_bridge/hw_config.hpp"
#include "rpc/hw_bridge/joint_layout.hpp"
#include "rpc/imu_t.hpp"
#include "rpc/joint_command_t.hpp"
#include "rpc/sensors_t.hpp"

namespace rpc::hw_bridge {

enum class CommandResult { kAccepted, kRejectedSize, kRejectedNonFinite, kRejectedByBus };

class HwBridgeCore {
 public:
  /// transports[i] carries cfg.can.buses[i] (borrowed; must outlive the core).
  HwBridgeCore(const HwBridgeConfig& cfg, JointLayout layout,
               const std::vector<rpc::can::CanTransport*>& transports);

  rpc::can::MotorBus& bus() { return bus_; }
  const rpc::can::MotorBus& bus() const { return bus_; }
  const JointLayout& layout() const { return layout_; }

  /// Enter motor mode on every motor and wait (wall) up to timeout_us until each replied once.
  /// Returns true when all did; missing_motors() names the others.
  bool start(int64_t now_us, int64_t timeout_us);
  std::string missing_motors() const;

  CommandResult accept_command(const rpc::joint_command_t& cmd, int64_t now_us);
  void set_estop(bool engaged);
  void on_imu(const rpc::imu_t& m, int64_t robot_now_us);
  /// Foot force source: uses m.num_feet / m.foot_wrench only. Returns false (ignored) when
  /// num_feet differs from the config or a value is not finite.
  bool on_foot_wrench(const rpc::sensors_t& m, int64_t robot_now_us);

  void tick(int64_t now_us, int reply_wait_us);
  /// Exit motor mode on every motor (idempotent; also done by the bus destructor).
  void stop() { bus_.stop(); }

  void fill_sensors(rpc::sensors_t& msg, int64_t utime, int64_t seq) const;
  int8_t bridge_mode() const;
  bool imu_received() const { return imu_us_ >= 0; }
  bool imu_stale() const { return imu_stale_; }
  bool imu_fault() const { return imu_fault_; }
  bool foot_force_stale() const { return foot_stale_; }
  bool estop() const { return estop_; }
  int64_t rejected_nonfinite() const { return rejected_nonfinite_; }
  int64_t rejected_size() const { return rejected_size_; }
  /// "motor fault: silent (joint2, joint5); e-stop; IMU stale 120 ms" or "" when healthy.
  std::string describe_faults() const;

 private:
  void check_imu(int64_t now_us);
  void check_foot_force(int64_t now_us);
  void apply_estop_input();

  HwBridgeConfig cfg_;
  JointLayout layout_;
  rpc::can::MotorBus bus_;
  std::vector<rpc::can::JointCommand> cmd_;  // per motor
  rpc::imu_t imu_;
  int64_t imu_us_ = -1;  // robot time of the newest sample's arrival
  int64_t imu_age_us_ = 0;
  bool imu_stale_ = false;
  bool imu_fault_ = false;
  bool estop_ = false;
  std::vector<double> foot_wrench_;  // num_feet x 6, row-major
  int64_t foot_us_ = -1;
  bool foot_stale_ = false;
  int64_t rejected_nonfinite_ = 0;
  int64_t rejected_size_ = 0;
};

}  // namespace rpc::hw_bridge
