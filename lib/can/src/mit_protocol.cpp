#include "rpc/can/mit_protocol.hpp"

#include <cmath>
#include <cstring>

namespace rpc::can {
namespace {

constexpr std::uint32_t maxCode(int bits) { return (1u << bits) - 1u; }

bool anyNaN(const MotorCommand& c) {
  return std::isnan(c.p_des) || std::isnan(c.v_des) || std::isnan(c.kp) || std::isnan(c.kd) ||
         std::isnan(c.t_ff);
}

bool outside(double x, double lo, double hi) { return x < lo || x > hi; }

std::uint8_t clampMask(const MotorCommand& c, const MotorRanges& r) {
  std::uint8_t m = 0;
  if (outside(c.p_des, r.p_min, r.p_max)) m |= kClampP;
  if (outside(c.v_des, r.v_min, r.v_max)) m |= kClampV;
  if (outside(c.kp, 0.0, r.kp_max)) m |= kClampKp;
  if (outside(c.kd, 0.0, r.kd_max)) m |= kClampKd;
  if (outside(c.t_ff, r.t_min, r.t_max)) m |= kClampT;
  return m;
}

bool isSpecialPattern(const std::uint8_t* d) {
  for (int i = 0; i < 7; ++i) {
    if (d[i] != 0xFF) return false;
  }
  return d[7] >= 0xFC && d[7] <= 0xFE;
}

void writeCommandBytes(std::uint32_t p, std::uint32_t v, std::uint32_t kp, std::uint32_t kd,
                       std::uint32_t t, std::uint8_t* d) {
  d[0] = static_cast<std::uint8_t>(p >> 8);
  d[1] = static_cast<std::uint8_t>(p & 0xFF);
  d[2] = static_cast<std::uint8_t>(v >> 4);
  d[3] = static_cast<std::uint8_t>(((v & 0xF) << 4) | (kp >> 8));
  d[4] = static_cast<std::uint8_t>(kp & 0xFF);
  d[5] = static_cast<std::uint8_t>(kd >> 4);
  d[6] = static_cast<std::uint8_t>(((kd & 0xF) << 4) | (t >> 8));
  d[7] = static_cast<std::uint8_t>(t & 0xFF);
}

}  // namespace

std::uint32_t floatToUint(double x, double lo, double hi, int bits) noexcept {
  const double top = static_cast<double>(maxCode(bits));
  if (!(x > lo)) return 0u;  // also catches -Inf
  if (!(x < hi)) return maxCode(bits);
  const double u = std::round((x - lo) / (hi - lo) * top);
  if (u <= 0.0) return 0u;
  if (u >= top) return maxCode(bits);
  return static_cast<std::uint32_t>(u);
}

double uintToFloat(std::uint32_t u, double lo, double hi, int bits) noexcept {
  const std::uint32_t code = u & maxCode(bits);
  return lo + static_cast<double>(code) * (hi - lo) / static_cast<double>(maxCode(bits));
}

double quantStep(double lo, double hi, int bits) noexcept {
  return (hi - lo) / static_cast<double>(maxCode(bits));
}

PackResult packCommand(const MotorCommand& cmd, const MotorRanges& r, std::uint32_t motor_id,
                       can_frame& frame) noexcept {
  PackResult res;
  if (anyNaN(cmd)) return res;
  res.clamped = clampMask(cmd, r);
  const std::uint32_t p = floatToUint(cmd.p_des, r.p_min, r.p_max, 16);
  const std::uint32_t v = floatToUint(cmd.v_des, r.v_min, r.v_max, 12);
  const std::uint32_t kp = floatToUint(cmd.kp, 0.0, r.kp_max, 12);
  std::uint32_t kd = floatToUint(cmd.kd, 0.0, r.kd_max, 12);
  const std::uint32_t t = floatToUint(cmd.t_ff, r.t_min, r.t_max, 12);
  std::memset(&frame, 0, sizeof(frame));
  frame.can_id = motor_id & CAN_SFF_MASK;
  frame.can_dlc = 8;
  writeCommandBytes(p, v, kp, kd, t, frame.data);
  if (isSpecialPattern(frame.data)) {
    kd -= 1u;  // never alias enter/exit/zero
    writeCommandBytes(p, v, kp, kd, t, frame.data);
  }
  res.ok = true;
  return res;
}

bool unpackCommand(const can_frame& frame, const MotorRanges& r, MotorCommand& cmd) noexcept {
  if (frame.can_dlc != 8 || specialFrameKind(frame) != SpecialFrame::kNone) return false;
  const std::uint8_t* d = frame.data;
  const std::uint32_t p = (std::uint32_t{d[0]} << 8) | d[1];
  const std::uint32_t v = (std::uint32_t{d[2]} << 4) | (d[3] >> 4);
  const std::uint32_t kp = ((std::uint32_t{d[3]} & 0xF) << 8) | d[4];
  const std::uint32_t kd = (std::uint32_t{d[5]} << 4) | (d[6] >> 4);
  const std::uint32_t t = ((std::uint32_t{d[6]} & 0xF) << 8) | d[7];
  cmd.p_des = uintToFloat(p, r.p_min, r.p_max, 16);
  cmd.v_des = uintToFloat(v, r.v_min, r.v_max, 12);
  cmd.kp = uintToFloat(kp, 0.0, r.kp_max, 12);
  cmd.kd = uintToFloat(kd, 0.0, r.kd_max, 12);
  cmd.t_ff = uintToFloat(t, r.t_min, r.t_max, 12);
  return true;
}

bool packReply(const MotorReply& reply, const MotorRanges& r, int length,
               std::uint32_t reply_can_id, can_frame& frame) noexcept {
  if (length != 6 && length != 8) return false;
  if (std::isnan(reply.position) || std::isnan(reply.velocity) || std::isnan(reply.current)) {
    return false;
  }
  const std::uint32_t p = floatToUint(reply.position, r.p_min, r.p_max, 16);
  const std::uint32_t v = floatToUint(reply.velocity, r.v_min, r.v_max, 12);
  const std::uint32_t i = floatToUint(reply.current, r.i_min, r.i_max, 12);
  std::memset(&frame, 0, sizeof(frame));
  frame.can_id = reply_can_id & CAN_SFF_MASK;
  frame.can_dlc = static_cast<std::uint8_t>(length);
  std::uint8_t* d = frame.data;
  d[0] = reply.motor_id;
  d[1] = static_cast<std::uint8_t>(p >> 8);
  d[2] = static_cast<std::uint8_t>(p & 0xFF);
  d[3] = static_cast<std::uint8_t>(v >> 4);
  d[4] = static_cast<std::uint8_t>(((v & 0xF) << 4) | (i >> 8));
  d[5] = static_cast<std::uint8_t>(i & 0xFF);
  if (length == 8) {
    d[6] = reply.temperature;
    d[7] = reply.error_code;
  }
  return true;
}

bool unpackReply(const can_frame& frame, const MotorRanges& r, MotorReply& reply) noexcept {
  if (frame.can_dlc != 6 && frame.can_dlc != 8) return false;
  const std::uint8_t* d = frame.data;
  const std::uint32_t p = (std::uint32_t{d[1]} << 8) | d[2];
  const std::uint32_t v = (std::uint32_t{d[3]} << 4) | (d[4] >> 4);
  const std::uint32_t i = ((std::uint32_t{d[4]} & 0xF) << 8) | d[5];
  reply.motor_id = d[0];
  reply.position = uintToFloat(p, r.p_min, r.p_max, 16);
  reply.velocity = uintToFloat(v, r.v_min, r.v_max, 12);
  reply.current = uintToFloat(i, r.i_min, r.i_max, 12);
  reply.has_status = frame.can_dlc == 8;
  reply.temperature = reply.has_status ? d[6] : 0;
  reply.error_code = reply.has_status ? d[7] : 0;
  return true;
}

void makeSpecialFrame(SpecialFrame kind, std::uint32_t motor_id, can_frame& frame) noexcept {
  std::memset(&frame, 0, sizeof(frame));
  frame.can_id = motor_id & CAN_SFF_MASK;
  frame.can_dlc = 8;
  std::memset(frame.data, 0xFF, 7);
  frame.data[7] = static_cast<std::uint8_t>(kind);
}

SpecialFrame specialFrameKind(const can_frame& frame) noexcept {
  if (frame.can_dlc != 8 || !isSpecialPattern(frame.data)) return SpecialFrame::kNone;
  return static_cast<SpecialFrame>(frame.data[7]);
}

}  // namespace rpc::can
