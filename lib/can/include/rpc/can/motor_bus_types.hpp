// Plain data types reported by MotorBus: fault bits, per-motor status, bus statistics.
#pragma once

#include <cstdint>

#include "rpc/can/joint_motor_map.hpp"
#include "rpc/can/mit_protocol.hpp"

namespace rpc::can {

/// Latched fault causes (bit mask). Any fault puts every motor in damping.
enum FaultBits : std::uint32_t {
  kFaultNone = 0,
  kFaultMotorSilent = 1u << 0,  ///< a motor missed max_missed_replies consecutive replies
  kFaultEstop = 1u << 1,        ///< e-stop input was engaged
  kFaultLimit = 1u << 2,        ///< measured joint position/velocity beyond its limit
  kFaultMotorError = 1u << 3,   ///< a motor reported a nonzero error code (8-byte reply)
};

/// What the last tick commanded.
enum class CommandMode : std::uint8_t {
  kIdle,     ///< not started (or stopped): nothing sent
  kDamping,  ///< kp = 0, kd = damping_kd, tau = 0 (fault, e-stop, no/old command)
  kRamping,  ///< gains blending from damping to the command (start-up / recovery)
  kActive,   ///< the validated joint command at full gains
};

struct MotorStatus {
  JointState joint;             ///< latest measured joint-side state
  MotorReply reply;             ///< latest raw decoded reply (motor side, wrapped position)
  double motor_position = 0.0;  ///< rad, unwrapped (multi-turn) motor position
  MotorCommand last_command;    ///< last command sent (motor side, raw frame position, unclamped)
  bool ever_replied = false;
  bool replied = false;           ///< replied since the last command was sent
  int missed = 0;                 ///< consecutive ticks without a reply
  std::uint32_t faults = 0;       ///< FaultBits caused by this motor
  std::int64_t last_rtt_ns = -1;  ///< send -> reply time of the latest reply (monotonic clock)
  std::uint64_t replies = 0;
  std::uint64_t missed_total = 0;
};

struct MotorBusStats {
  std::uint64_t ticks = 0;
  std::uint64_t damping_ticks = 0;
  std::uint64_t commands_accepted = 0;
  std::uint64_t commands_rejected_nonfinite = 0;  ///< NaN/Inf anywhere in the command set
  std::uint64_t commands_rejected_invalid = 0;    ///< wrong size or negative gains
  std::uint64_t commands_clamped = 0;             ///< accepted sets that needed a limit clamp
  std::uint64_t frames_sent = 0;
  std::uint64_t send_failures = 0;
  std::uint64_t replies = 0;
  std::uint64_t replies_malformed = 0;      ///< reply id with dlc not 6/8
  std::uint64_t replies_unknown_motor = 0;  ///< data[0] names no configured motor
  std::uint64_t missed_replies = 0;
  std::uint64_t fault_events = 0;  ///< transitions from no fault to fault
};

}  // namespace rpc::can
