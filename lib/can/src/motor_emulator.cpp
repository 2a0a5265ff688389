#include "rpc/can/motor_emulator.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace rpc::can {
namespace {

/// x wrapped into [lo, lo + span).
double wrapInto(double x, double lo, double span) {
  double r = std::fmod(x - lo, span);
  if (r < 0.0) r += span;
  return lo + r;
}

}  // namespace

MotorEmulator::MotorEmulator(std::vector<EmulatedMotor> motors, CanTransport& transport,
                             MotorPlant plant)
    : motors_(std::move(motors)),
      transport_(transport),
      plant_(std::move(plant)),
      id_to_motor_(256, -1),
      state_(motors_.size()),
      silent_(motors_.size(), 0) {
  if (!plant_) throw std::invalid_argument("MotorEmulator: empty plant");
  std::vector<can_filter> filters;
  for (std::size_t i = 0; i < motors_.size(); ++i) {
    const std::uint32_t id = motors_[i].can_id;
    if (id > 255 || id_to_motor_[id] >= 0) {
      throw std::invalid_argument("MotorEmulator: bad or duplicate can_id " + std::to_string(id));
    }
    if (motors_[i].reply_length != 6 && motors_[i].reply_length != 8) {
      throw std::invalid_argument("MotorEmulator: reply_length must be 6 or 8");
    }
    id_to_motor_[id] = static_cast<std::int16_t>(i);
    filters.push_back(can_filter{id, CAN_SFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG});
  }
  transport_.setFilters(filters);
}

std::size_t MotorEmulator::processPending(int timeout_us) noexcept {
  can_frame f;
  std::size_t n = 0;
  if (!transport_.receive(f, timeout_us)) return 0;
  do {
    handle(f);
    ++n;
  } while (transport_.receive(f, 0));
  return n;
}

double MotorEmulator::unwrapCommand(std::size_t i, double p_raw) const noexcept {
  const MotorRanges& r = motors_[i].ranges;
  const double span = r.p_max - r.p_min;
  const double current = state_[i].last.q - state_[i].zero;  // position as the motor reads it
  double d = std::fmod(p_raw - wrapInto(current, r.p_min, span), span);
  if (d >= 0.5 * span) d -= span;
  if (d < -0.5 * span) d += span;
  return current + d + state_[i].zero;
}

void MotorEmulator::handle(const can_frame& frame) noexcept {
  if (frame.can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG | CAN_ERR_FLAG)) return;
  const std::int16_t idx = id_to_motor_[frame.can_id & 0xFF];
  if ((frame.can_id & CAN_SFF_MASK) > 255 || idx < 0) {
    ++stats_.foreign_frames;
    return;
  }
  const std::size_t i = static_cast<std::size_t>(idx);
  State& s = state_[i];
  const SpecialFrame kind = specialFrameKind(frame);
  MotorPlantInput in;
  if (kind != SpecialFrame::kNone) {
    ++stats_.special_frames;
    if (kind == SpecialFrame::kEnterMotorMode) {
      s.enabled = true;
      ++s.enter;
    } else if (kind == SpecialFrame::kExitMotorMode) {
      s.enabled = false;
      ++s.exit;
    } else {
      s.zero = s.last.q;
      ++s.zeroed;
    }
    in.q_des = s.last.q;
  } else {
    MotorCommand c;
    if (!unpackCommand(frame, motors_[i].ranges, c)) return;
    ++stats_.commands;
    if (s.enabled) {
      in = MotorPlantInput{unwrapCommand(i, c.p_des), c.v_des, c.kp, c.kd, c.t_ff, true};
    } else {
      in.q_des = s.last.q;
    }
  }
  in.enabled = s.enabled;
  reply(i, in);
}

void MotorEmulator::reply(std::size_t i, const MotorPlantInput& in) noexcept {
  State& s = state_[i];
  s.input = in;
  s.last = plant_(i, in);
  if (silent_all_.load(std::memory_order_relaxed) || silent_[i]) {
    ++stats_.replies_suppressed;
    return;
  }
  const EmulatedMotor& m = motors_[i];
  const double span = m.ranges.p_max - m.ranges.p_min;
  MotorReply r;
  r.motor_id = static_cast<std::uint8_t>(m.can_id);
  r.position = wrapInto(s.last.q - s.zero, m.ranges.p_min, span);
  r.velocity = s.last.qd;
  r.current = s.last.tau;
  r.temperature = s.last.temperature;
  r.error_code = s.last.error_code;
  can_frame f;
  if (!packReply(r, m.ranges, m.reply_length, m.reply_can_id, f)) {
    ++stats_.send_failures;
    return;
  }
  if (transport_.send(f)) {
    ++stats_.replies_sent;
  } else {
    ++stats_.send_failures;
  }
}

std::uint64_t MotorEmulator::specialCount(std::size_t i, SpecialFrame kind) const noexcept {
  switch (kind) {
    case SpecialFrame::kEnterMotorMode:
      return state_[i].enter;
    case SpecialFrame::kExitMotorMode:
      return state_[i].exit;
    case SpecialFrame::kSetZero:
      return state_[i].zeroed;
    default:
      return 0;
  }
}

}  // namespace rpc::can
