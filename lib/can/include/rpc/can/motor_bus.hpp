// MotorBus: the hardware-bridge core (no LCM). Holds N MIT-mode motors on one or more CAN
// transports, turns a joint-space command into one CAN command frame per motor per tick, decodes
// the replies into joint-space state, and enforces the safety behaviours.
//
// Cycle (caller-driven; times are robot time in microseconds, monotonic):
//   bus.start(t0)                 enter-motor-mode frame to every motor
//   loop every servo_dt:
//     bus.setCommand(cmd, n, t)   validate + store the newest joint command (any thread-unsafe
//                                 caller must serialise with tick())
//     bus.tick(t)                 1) drain pending replies 2) count missed replies, detect faults
//                                 3) send one command frame per motor
//     bus.collectReplies(wait)    optional: wait up to `wait` us until every motor replied
//     ... read status(i).joint ...
//   bus.stop()                    exit-motor-mode frame to every motor (also done by ~MotorBus)
//
// Safety (every fault is LATCHED until clearFaults(); any fault => every motor damping):
//  - silent motor: a motor without a reply for max_missed_replies consecutive ticks => fault
//    kFaultMotorSilent; damping is commanded from the next tick on, i.e. detection + reaction takes
//    max_missed_replies + 1 ticks after the first missing reply at most.
//  - e-stop: setEstop(true) => kFaultEstop; clearFaults() refuses while engaged.
//  - limits: q_des clamped to [q_min, q_max], qd_des to ±qd_max, tau_ff to ±tau_max (counted);
//    measured q beyond the limits by position_margin, or |qd| > qd_max => kFaultLimit.
//  - motor error byte != 0 (8-byte replies) => kFaultMotorError (if fault_on_motor_error).
//  - NaN/Inf anywhere in a command set => whole set rejected and counted; the previous valid
//    command stays in force. Negative gains or a wrong size are rejected likewise.
//  - command timeout: no valid command for command_timeout => damping (not latched).
//  - gain ramp: entering command mode (start-up, after a timeout or cleared fault) blends over
//    gain_ramp_time: kp = a*kp_cmd, kd = (1-a)*kd_damp + a*kd_cmd, tau = a*tau_ff, qd = a*qd_des,
//    a = (t - t_enter) / gain_ramp_time clamped to [0, 1].
//  - damping command: kp = 0, kd = damping_kd (joint side), q_des = measured q, qd_des = 0, tau =
//  0.
//
// Real-time safety: setCommand(), tick(), collectReplies(), sendExitMotorMode() are allocation-free
// (proven by tests/can). sendExitMotorMode() is async-signal-safe when the transports are
// CanSocket or UdpCanTransport (it only calls send(2)) and may be called from a signal handler.
// Not thread-safe: one thread drives a MotorBus. Transports are borrowed and must outlive it.
#pragma once

#include <poll.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "rpc/can/bridge_config.hpp"
#include "rpc/can/can_transport.hpp"
#include "rpc/can/joint_motor_map.hpp"
#include "rpc/can/motor_bus_types.hpp"
#include "rpc/can/multi_turn_tracker.hpp"

namespace rpc::can {

class MotorBus {
 public:
  /// transports[i] carries cfg.buses[i]. Installs a receive filter for the bus reply id on each.
  /// Throws std::invalid_argument on a size mismatch or null transport.
  MotorBus(BridgeConfig cfg, const std::vector<CanTransport*>& transports);
  ~MotorBus();
  MotorBus(const MotorBus&) = delete;
  MotorBus& operator=(const MotorBus&) = delete;

  std::size_t size() const noexcept { return motors_.size(); }
  /// Index of a joint by name, or -1 (configure time).
  int indexOf(const std::string& joint) const;
  const MotorConfig& motorConfig(std::size_t i) const { return cfg_.motors[i]; }
  const BridgeConfig& config() const noexcept { return cfg_; }

  /// Sends enter-motor-mode to every motor. Commands are damping until a valid command arrives.
  void start(std::int64_t now_us) noexcept;
  /// Enter-motor-mode again to every motor that never replied (a frame lost, a motor powered
  /// after the bridge started); returns how many were sent. Start-up only.
  int resendEnterMotorMode() noexcept;
  /// Validates and stores a full command set (n must equal size()). Returns false if rejected.
  bool setCommand(const JointCommand* cmd, std::size_t n, std::int64_t now_us) noexcept;
  /// E-stop input; engaging latches kFaultEstop.
  void setEstop(bool engaged) noexcept;
  /// Clears latched faults if the e-stop is released. Returns true if no fault remains.
  bool clearFaults() noexcept;
  /// One control tick (see the cycle above). No-op before start() or after stop().
  void tick(std::int64_t now_us) noexcept;
  /// Waits up to timeout_us for every motor to reply to the last tick. Returns motors replied.
  std::size_t collectReplies(int timeout_us) noexcept;
  /// Sends exit-motor-mode to every motor and stops ticking. Idempotent.
  void stop() noexcept;
  /// Sends exit-motor-mode to every motor (async-signal-safe with socket transports).
  void sendExitMotorMode() const noexcept;

  std::uint32_t faults() const noexcept { return faults_; }
  CommandMode mode() const noexcept { return mode_; }
  bool allReplied() const noexcept;
  const MotorStatus& status(std::size_t i) const { return status_[i]; }
  const MotorBusStats& stats() const noexcept { return stats_; }

 private:
  struct Motor {
    std::size_t bus;
    JointMotorMap map;
    MultiTurnTracker tracker;
    double damping_kd_motor;
    std::int64_t sent_ns;
  };

  void drainReplies() noexcept;
  void handleFrame(std::size_t bus, const can_frame& frame) noexcept;
  void accountReplies() noexcept;
  void checkMeasuredLimits(std::size_t i) noexcept;
  void raiseFault(std::uint32_t bits) noexcept;
  CommandMode decideMode(std::int64_t now_us) noexcept;
  JointCommand blendedCommand(std::size_t i, CommandMode mode, double alpha) const noexcept;
  void sendCommand(std::size_t i, const JointCommand& j) noexcept;
  bool waitAny(int timeout_us) noexcept;

  BridgeConfig cfg_;
  std::vector<CanTransport*> transports_;
  std::vector<std::array<std::int16_t, 256>> id_to_motor_;  // per bus: data[0] -> motor index
  std::vector<Motor> motors_;
  std::vector<MotorStatus> status_;
  std::vector<JointCommand> command_;  // validated, limit-clamped joint command
  std::vector<pollfd> pollfds_;
  std::vector<can_frame> exit_frames_;
  MotorBusStats stats_;
  std::uint32_t faults_ = kFaultNone;
  CommandMode mode_ = CommandMode::kIdle;
  bool running_ = false;
  bool estop_input_ = false;
  bool has_command_ = false;
  bool sent_once_ = false;
  std::int64_t last_command_us_ = 0;
  std::int64_t ramp_start_us_ = -1;
};

}  // namespace rpc::can
