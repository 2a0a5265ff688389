// MIT-mode ("Mini-Cheetah" / T-motor AK) motor protocol: frame packing and unpacking.
//
// All values here are MOTOR-SIDE, SI units: rad, rad/s, N·m/rad, N·m·s/rad, N·m.
// Joint-side conversion lives in JointMotorMap.
//
// Quantisation: a field of B bits over [lo, hi] uses the linear map
//   u = round((clamp(x, lo, hi) - lo) / (hi - lo) * (2^B - 1)),   x' = lo + u * (hi - lo) / (2^B -
//   1)
// so a round trip is within half a step (step = (hi - lo) / (2^B - 1)) for in-range values.
// Out-of-range values (including ±Inf) are CLAMPED to [lo, hi] before packing; NaN is REFUSED.
// kp and kd ranges are [0, KP_MAX] and [0, KD_MAX].
//
// Command frame (host -> motor), CAN id = motor id, DLC 8, big-endian bit fields:
//   byte 0: p[15:8]   byte 1: p[7:0]                       p  : 16 bit position
//   byte 2: v[11:4]   byte 3: v[3:0]<<4 | kp[11:8]          v  : 12 bit velocity
//   byte 4: kp[7:0]   byte 5: kd[11:4]                      kp : 12 bit
//   byte 6: kd[3:0]<<4 | t[11:8]   byte 7: t[7:0]           kd : 12 bit, t : 12 bit torque ff
// Reply frame (motor -> host), CAN id = the bus's reply id, data[0] = motor id:
//   byte 0: motor id
//   byte 1: p[15:8]   byte 2: p[7:0]                        p : 16 bit position
//   byte 3: v[11:4]   byte 4: v[3:0]<<4 | i[11:8]           v : 12 bit velocity
//   byte 5: i[7:0]                                          i : 12 bit current/torque over [I_MIN,
//   I_MAX] 6-byte form ends here. 8-byte form adds: byte 6: temperature, degrees Celsius, unsigned
//   (0..255) byte 7: error code (0 = no error; any other value is a driver fault)
// Special frames (host -> motor), DLC 8: FF FF FF FF FF FF FF xx with
//   xx = FC enter motor mode, FD exit motor mode, FE set current position as zero.
// A command whose packed bytes would equal a special frame (all fields at their maximum) has its
// kd lowered by one LSB so it can never be mistaken for one.
//
// Real-time safety: every function is allocation-free, lock-free and noexcept.
#pragma once

#include <linux/can.h>

#include <cstdint>

namespace rpc::can {

/// Per-motor encoding ranges (motor side). Preconditions: min < max, kp_max > 0, kd_max > 0.
struct MotorRanges {
  double p_min = -12.5, p_max = 12.5;  ///< rad
  double v_min = -50.0, v_max = 50.0;  ///< rad/s
  double kp_max = 500.0;               ///< N·m/rad
  double kd_max = 5.0;                 ///< N·m·s/rad
  double t_min = -18.0, t_max = 18.0;  ///< N·m, command torque feed-forward
  double i_min = -18.0, i_max = 18.0;  ///< reply current/torque field range (N·m or A)
};

/// One impedance command in motor space.
struct MotorCommand {
  double p_des = 0.0;  ///< rad
  double v_des = 0.0;  ///< rad/s
  double kp = 0.0;     ///< N·m/rad
  double kd = 0.0;     ///< N·m·s/rad
  double t_ff = 0.0;   ///< N·m
};

/// One decoded reply in motor space.
struct MotorReply {
  std::uint8_t motor_id = 0;
  double position = 0.0;         ///< rad, within [p_min, p_max]
  double velocity = 0.0;         ///< rad/s
  double current = 0.0;          ///< reply field over [i_min, i_max] (torque or current)
  std::uint8_t temperature = 0;  ///< °C, 8-byte form only (0 otherwise)
  std::uint8_t error_code = 0;   ///< 8-byte form only (0 otherwise)
  bool has_status = false;       ///< true for the 8-byte form
};

/// Bit mask of fields clamped while packing (for statistics and tests).
enum ClampBits : std::uint8_t {
  kClampP = 1u << 0,
  kClampV = 1u << 1,
  kClampKp = 1u << 2,
  kClampKd = 1u << 3,
  kClampT = 1u << 4,
};

/// Outcome of packing: ok == false means a NaN was refused and the frame was not written.
struct PackResult {
  bool ok = false;
  std::uint8_t clamped = 0;  ///< ClampBits
};

enum class SpecialFrame : std::uint8_t {
  kNone = 0,
  kEnterMotorMode = 0xFC,
  kExitMotorMode = 0xFD,
  kSetZero = 0xFE
};

/// Float -> unsigned of `bits` bits over [lo, hi]; clamps; precondition: x not NaN, lo < hi.
std::uint32_t floatToUint(double x, double lo, double hi, int bits) noexcept;
/// Unsigned of `bits` bits -> float over [lo, hi].
double uintToFloat(std::uint32_t u, double lo, double hi, int bits) noexcept;
/// Quantisation step of a field: (hi - lo) / (2^bits - 1).
double quantStep(double lo, double hi, int bits) noexcept;

/// Packs a command into `frame` (can_id = motor_id, dlc = 8). NaN in any field -> {ok=false}.
PackResult packCommand(const MotorCommand& cmd, const MotorRanges& r, std::uint32_t motor_id,
                       can_frame& frame) noexcept;
/// Decodes a command frame (emulator side). Returns false unless dlc == 8 and not special.
bool unpackCommand(const can_frame& frame, const MotorRanges& r, MotorCommand& cmd) noexcept;

/// Packs a reply. length must be 6 or 8 (else returns false). NaN refused, values clamped.
bool packReply(const MotorReply& reply, const MotorRanges& r, int length,
               std::uint32_t reply_can_id, can_frame& frame) noexcept;
/// Decodes a reply of dlc 6 or 8. Returns false for any other length.
bool unpackReply(const can_frame& frame, const MotorRanges& r, MotorReply& reply) noexcept;

/// Writes a special frame to `frame` (can_id = motor_id, dlc 8). kind must not be kNone.
void makeSpecialFrame(SpecialFrame kind, std::uint32_t motor_id, can_frame& frame) noexcept;
/// Classifies a frame: kNone unless it is exactly one of the three special frames.
SpecialFrame specialFrameKind(const can_frame& frame) noexcept;

}  // namespace rpc::can
