// MotorEmulator: plays N MIT-mode motors on one CanTransport with the same protocol as the real
// drivers, so MotorBus (and the hw_bridge) can run without hardware.
//
// For every command frame addressed to one of its motors (CAN id = motor id), it decodes the
// command, calls the plant, and answers with one reply frame (6- or 8-byte form, on the bus reply
// id, data[0] = motor id). Special frames: enter motor mode enables the motor, exit disables it,
// set-zero makes the current position the new zero; each is answered with a reply like a command.
// While a motor is disabled its plant receives enabled = false and zero gains/torque.
//
// Positions: the plant works in the unwrapped (multi-turn) motor frame. A command position (which
// is within [p_min, p_max]) is interpreted as the nearest position to the plant's current one that
// is congruent modulo the span; reply positions are wrapped into [p_min, p_max).
//
// Silence: setSilent(true) (all motors) or setMotorSilent(i, true) stops replies (commands are
// still consumed and counted) — used to test fault detection.
// Real-time safety: processPending() is allocation-free provided the plant is. Not thread-safe:
// one thread drives an emulator (setSilent() may be called from another thread: it is atomic).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "rpc/can/can_transport.hpp"
#include "rpc/can/mit_protocol.hpp"

namespace rpc::can {

/// What the plant receives (motor side; q_des unwrapped as described above).
struct MotorPlantInput {
  double q_des = 0.0, qd_des = 0.0, kp = 0.0, kd = 0.0, tau_ff = 0.0;
  bool enabled = false;
};

/// What the plant returns (motor side; q unwrapped, tau in the reply field's unit).
struct MotorPlantOutput {
  double q = 0.0, qd = 0.0, tau = 0.0;
  std::uint8_t temperature = 30;
  std::uint8_t error_code = 0;
};

/// plant(motor_index, input) -> output. Called once per received command/special frame.
using MotorPlant = std::function<MotorPlantOutput(std::size_t, const MotorPlantInput&)>;

struct EmulatedMotor {
  std::uint32_t can_id = 1;
  MotorRanges ranges;
  int reply_length = 8;            ///< 6 or 8
  std::uint32_t reply_can_id = 0;  ///< CAN id of replies
};

struct MotorEmulatorStats {
  std::uint64_t commands = 0;
  std::uint64_t special_frames = 0;
  std::uint64_t replies_sent = 0;
  std::uint64_t replies_suppressed = 0;  ///< not sent because silent
  std::uint64_t send_failures = 0;
  std::uint64_t foreign_frames = 0;  ///< frames for ids we do not play
};

class MotorEmulator {
 public:
  /// Installs receive filters for the motor ids on `transport` (borrowed; must outlive this).
  MotorEmulator(std::vector<EmulatedMotor> motors, CanTransport& transport, MotorPlant plant);

  /// Handles received frames: waits up to timeout_us for the first, then drains what is queued.
  /// Returns the number of frames handled.
  std::size_t processPending(int timeout_us) noexcept;

  void setSilent(bool silent) noexcept { silent_all_.store(silent); }
  void setMotorSilent(std::size_t i, bool silent) noexcept { silent_[i] = silent ? 1 : 0; }
  bool enabled(std::size_t i) const noexcept { return state_[i].enabled; }
  /// Last plant input of motor i (for tests).
  const MotorPlantInput& lastInput(std::size_t i) const noexcept { return state_[i].input; }
  /// Special frames of each kind received by motor i.
  std::uint64_t specialCount(std::size_t i, SpecialFrame kind) const noexcept;
  const MotorEmulatorStats& stats() const noexcept { return stats_; }
  std::size_t size() const noexcept { return motors_.size(); }

 private:
  struct State {
    bool enabled = false;
    double zero = 0.0;      // plant position that reads as 0
    MotorPlantOutput last;  // last plant output
    MotorPlantInput input;
    std::uint64_t enter = 0, exit = 0, zeroed = 0;
  };

  void handle(const can_frame& frame) noexcept;
  void reply(std::size_t i, const MotorPlantInput& in) noexcept;
  double unwrapCommand(std::size_t i, double p_raw) const noexcept;

  std::vector<EmulatedMotor> motors_;
  CanTransport& transport_;
  MotorPlant plant_;
  std::vector<std::int16_t> id_to_motor_;  // 256 entries
  std::vector<State> state_;
  std::vector<std::uint8_t> silent_;
  std::atomic<bool> silent_all_{false};
  MotorEmulatorStats stats_;
};

}  // namespace rpc::can
