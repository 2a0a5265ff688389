#include "rpc/can/motor_bus.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "monotonic_ns.hpp"

namespace rpc::can {
namespace {

bool finite(const JointCommand& c) {
  return std::isfinite(c.q) && std::isfinite(c.qd) && std::isfinite(c.tau_ff) &&
         std::isfinite(c.kp) && std::isfinite(c.kd);
}

/// Clamps x into [lo, hi]; sets `clamped` when it had to.
double clampTo(double x, double lo, double hi, bool& clamped) {
  if (x < lo) {
    clamped = true;
    return lo;
  }
  if (x > hi) {
    clamped = true;
    return hi;
  }
  return x;
}

}  // namespace

MotorBus::MotorBus(BridgeConfig cfg, const std::vector<CanTransport*>& transports)
    : cfg_(std::move(cfg)), transports_(transports) {
  if (transports_.size() != cfg_.buses.size()) {
    throw std::invalid_argument("MotorBus: " + std::to_string(cfg_.buses.size()) +
                                " buses configured but " + std::to_string(transports_.size()) +
                                " transports given");
  }
  std::array<std::int16_t, 256> none;
  none.fill(-1);
  id_to_motor_.assign(cfg_.buses.size(), none);
  for (std::size_t b = 0; b < cfg_.buses.size(); ++b) {
    if (transports_[b] == nullptr)
      throw std::invalid_argument("MotorBus: null transport for " + cfg_.buses[b].name);
    transports_[b]->setFilters(
        {can_filter{cfg_.buses[b].reply_can_id, CAN_SFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG}});
    pollfds_.push_back(pollfd{transports_[b]->pollFd(), POLLIN, 0});
  }
  for (std::size_t i = 0; i < cfg_.motors.size(); ++i) {
    const MotorConfig& m = cfg_.motors[i];
    std::size_t bus = cfg_.buses.size();
    for (std::size_t b = 0; b < cfg_.buses.size(); ++b) {
      if (cfg_.buses[b].name == m.bus) bus = b;
    }
    if (bus == cfg_.buses.size())
      throw std::invalid_argument("MotorBus: motor " + m.joint + ": unknown bus " + m.bus);
    if (m.can_id > 255 || id_to_motor_[bus][m.can_id] >= 0) {
      throw std::invalid_argument("MotorBus: motor " + m.joint + ": bad or duplicate can_id");
    }
    id_to_motor_[bus][m.can_id] = static_cast<std::int16_t>(i);
    const double g2 = m.gear_ratio * m.gear_ratio;
    motors_.push_back(Motor{bus, JointMotorMap(m), MultiTurnTracker(m.ranges.p_min, m.ranges.p_max),
                            m.damping_kd / g2, 0});
    can_frame f;
    makeSpecialFrame(SpecialFrame::kExitMotorMode, m.can_id, f);
    exit_frames_.push_back(f);
  }
  status_.resize(motors_.size());
  command_.resize(motors_.size());
}

MotorBus::~MotorBus() { stop(); }

int MotorBus::indexOf(const std::string& joint) const {
  for (std::size_t i = 0; i < cfg_.motors.size(); ++i) {
    if (cfg_.motors[i].joint == joint) return static_cast<int>(i);
  }
  return -1;
}

void MotorBus::start(std::int64_t now_us) noexcept {
  for (std::size_t i = 0; i < motors_.size(); ++i) {
    can_frame f;
    makeSpecialFrame(SpecialFrame::kEnterMotorMode, cfg_.motors[i].can_id, f);
    if (transports_[motors_[i].bus]->send(f)) {
      ++stats_.frames_sent;
    } else {
      ++stats_.send_failures;
    }
  }
  running_ = true;
  sent_once_ = false;
  ramp_start_us_ = -1;
  last_command_us_ = now_us;
}

int MotorBus::resendEnterMotorMode() noexcept {
  int n = 0;
  for (std::size_t i = 0; i < motors_.size(); ++i) {
    if (status(i).ever_replied) continue;
    can_frame f;
    makeSpecialFrame(SpecialFrame::kEnterMotorMode, cfg_.motors[i].can_id, f);
    if (transports_[motors_[i].bus]->send(f)) {
      ++stats_.frames_sent;
      ++n;
    } else {
      ++stats_.send_failures;
    }
  }
  return n;
}

bool MotorBus::setCommand(const JointCommand* cmd, std::size_t n, std::int64_t now_us) noexcept {
  if (cmd == nullptr || n != motors_.size()) {
    ++stats_.commands_rejected_invalid;
    return false;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!finite(cmd[i])) {
      ++stats_.commands_rejected_nonfinite;
      return false;
    }
    if (cmd[i].kp < 0.0 || cmd[i].kd < 0.0) {
      ++stats_.commands_rejected_invalid;
      return false;
    }
  }
  bool clamped = false;
  for (std::size_t i = 0; i < n; ++i) {
    const JointLimits& l = cfg_.motors[i].limits;
    JointCommand& c = command_[i];
    c = cmd[i];
    c.q = clampTo(c.q, l.q_min, l.q_max, clamped);
    c.qd = clampTo(c.qd, -l.qd_max, l.qd_max, clamped);
    c.tau_ff = clampTo(c.tau_ff, -l.tau_max, l.tau_max, clamped);
  }
  if (clamped) ++stats_.commands_clamped;
  ++stats_.commands_accepted;
  has_command_ = true;
  last_command_us_ = now_us;
  return true;
}

void MotorBus::setEstop(bool engaged) noexcept {
  estop_input_ = engaged;
  if (engaged) raiseFault(kFaultEstop);
}

bool MotorBus::clearFaults() noexcept {
  if (estop_input_) return false;
  faults_ = kFaultNone;
  for (MotorStatus& s : status_) {
    s.faults = kFaultNone;
    s.missed = 0;
  }
  return true;
}

void MotorBus::raiseFault(std::uint32_t bits) noexcept {
  if (faults_ == kFaultNone) ++stats_.fault_events;
  faults_ |= bits;
}

void MotorBus::handleFrame(std::size_t bus, const can_frame& frame) noexcept {
  if ((frame.can_id & CAN_EFF_FLAG) ||
      (frame.can_id & CAN_SFF_MASK) != cfg_.buses[bus].reply_can_id) {
    return;  // not a reply on this bus (filters normally drop these)
  }
  if (frame.can_dlc != 6 && frame.can_dlc != 8) {
    ++stats_.replies_malformed;
    return;
  }
  const std::int16_t idx = id_to_motor_[bus][frame.data[0]];
  if (idx < 0) {
    ++stats_.replies_unknown_motor;
    return;
  }
  Motor& m = motors_[static_cast<std::size_t>(idx)];
  MotorStatus& s = status_[static_cast<std::size_t>(idx)];
  unpackReply(frame, cfg_.motors[static_cast<std::size_t>(idx)].ranges, s.reply);
  s.motor_position = m.tracker.update(s.reply.position);
  s.joint = m.map.stateToJoint(s.motor_position, s.reply.velocity, s.reply.current);
  if (!s.replied) s.last_rtt_ns = detail::monotonicNs() - m.sent_ns;
  s.replied = true;
  s.ever_replied = true;
  ++s.replies;
  ++stats_.replies;
  checkMeasuredLimits(static_cast<std::size_t>(idx));
}

void MotorBus::checkMeasuredLimits(std::size_t i) noexcept {
  const MotorConfig& c = cfg_.motors[i];
  MotorStatus& s = status_[i];
  const double margin = cfg_.safety.position_margin;
  std::uint32_t bits = 0;
  if (s.joint.q < c.limits.q_min - margin || s.joint.q > c.limits.q_max + margin ||
      std::fabs(s.joint.qd) > c.limits.qd_max) {
    bits |= kFaultLimit;
  }
  if (cfg_.safety.fault_on_motor_error && s.reply.error_code != 0) bits |= kFaultMotorError;
  if (bits != 0) {
    s.faults |= bits;
    raiseFault(bits);
  }
}

void MotorBus::drainReplies() noexcept {
  can_frame f;
  for (std::size_t b = 0; b < transports_.size(); ++b) {
    while (transports_[b]->receive(f, 0)) handleFrame(b, f);
  }
}

void MotorBus::accountReplies() noexcept {
  const int limit = cfg_.safety.max_missed_replies;
  for (MotorStatus& s : status_) {
    if (s.replied) {
      s.missed = 0;
      continue;
    }
    ++s.missed;
    ++s.missed_total;
    ++stats_.missed_replies;
    if (s.missed >= limit) {
      s.faults |= kFaultMotorSilent;
      raiseFault(kFaultMotorSilent);
    }
  }
}

CommandMode MotorBus::decideMode(std::int64_t now_us) noexcept {
  const double age_s = static_cast<double>(now_us - last_command_us_) * 1e-6;
  if (faults_ != kFaultNone || estop_input_ || !has_command_ ||
      age_s > cfg_.safety.command_timeout) {
    ramp_start_us_ = -1;
    return CommandMode::kDamping;
  }
  if (ramp_start_us_ < 0) ramp_start_us_ = now_us;
  const double ramp = cfg_.safety.gain_ramp_time;
  if (ramp <= 0.0 || static_cast<double>(now_us - ramp_start_us_) * 1e-6 >= ramp) {
    return CommandMode::kActive;
  }
  return CommandMode::kRamping;
}

JointCommand MotorBus::blendedCommand(std::size_t i, CommandMode mode,
                                      double alpha) const noexcept {
  const JointCommand& c = command_[i];
  const double kd_damp = cfg_.motors[i].damping_kd;
  JointCommand j;
  if (mode == CommandMode::kDamping) {
    j.q = status_[i].joint.q;
    j.kd = kd_damp;
    return j;
  }
  j.q = c.q;
  j.qd = alpha * c.qd;
  j.tau_ff = alpha * c.tau_ff;
  j.kp = alpha * c.kp;
  j.kd = (1.0 - alpha) * kd_damp + alpha * c.kd;
  return j;
}

void MotorBus::sendCommand(std::size_t i, const JointCommand& j) noexcept {
  Motor& m = motors_[i];
  MotorStatus& s = status_[i];
  MotorCommand mc = m.map.toMotor(j);
  if (m.tracker.initialised()) mc.p_des = m.tracker.toRaw(mc.p_des);
  s.last_command = mc;
  can_frame f;
  const PackResult pr = packCommand(mc, cfg_.motors[i].ranges, cfg_.motors[i].can_id, f);
  s.replied = false;
  m.sent_ns = detail::monotonicNs();
  if (pr.ok && transports_[m.bus]->send(f)) {
    ++stats_.frames_sent;
  } else {
    ++stats_.send_failures;
  }
}

void MotorBus::tick(std::int64_t now_us) noexcept {
  if (!running_) return;
  drainReplies();
  if (sent_once_) accountReplies();
  mode_ = decideMode(now_us);
  double alpha = 1.0;
  if (mode_ == CommandMode::kRamping) {
    alpha = static_cast<double>(now_us - ramp_start_us_) * 1e-6 / cfg_.safety.gain_ramp_time;
    alpha = std::clamp(alpha, 0.0, 1.0);
  }
  for (std::size_t i = 0; i < motors_.size(); ++i) sendCommand(i, blendedCommand(i, mode_, alpha));
  sent_once_ = true;
  ++stats_.ticks;
  if (mode_ == CommandMode::kDamping) ++stats_.damping_ticks;
}

bool MotorBus::allReplied() const noexcept {
  return std::all_of(status_.begin(), status_.end(),
                     [](const MotorStatus& s) { return s.replied; });
}

bool MotorBus::waitAny(int timeout_us) noexcept {
  const bool all_fds =
      std::all_of(pollfds_.begin(), pollfds_.end(), [](const pollfd& p) { return p.fd >= 0; });
  if (!all_fds || pollfds_.size() == 1) {
    // One transport (or in-process ones): block on the first, poll the others.
    can_frame f;
    bool got = false;
    for (std::size_t b = 0; b < transports_.size(); ++b) {
      const int wait = b == 0 ? timeout_us : 0;
      if (transports_[b]->receive(f, wait)) {
        handleFrame(b, f);
        got = true;
      }
    }
    return got;
  }
  timespec ts{static_cast<time_t>(timeout_us / 1000000),
              static_cast<long>(timeout_us % 1000000) * 1000};
  return ::ppoll(pollfds_.data(), pollfds_.size(), &ts, nullptr) > 0;
}

std::size_t MotorBus::collectReplies(int timeout_us) noexcept {
  const std::int64_t deadline =
      detail::monotonicNs() + static_cast<std::int64_t>(timeout_us) * 1000;
  drainReplies();
  while (!allReplied()) {
    const std::int64_t left_ns = deadline - detail::monotonicNs();
    if (left_ns <= 0) break;
    waitAny(static_cast<int>((left_ns + 999) / 1000));
    drainReplies();
  }
  return static_cast<std::size_t>(std::count_if(status_.begin(), status_.end(),
                                                [](const MotorStatus& s) { return s.replied; }));
}

void MotorBus::sendExitMotorMode() const noexcept {
  for (std::size_t i = 0; i < motors_.size(); ++i)
    transports_[motors_[i].bus]->send(exit_frames_[i]);
}

void MotorBus::stop() noexcept {
  if (!running_) return;
  running_ = false;
  mode_ = CommandMode::kIdle;
  for (std::size_t i = 0; i < motors_.size(); ++i) {
    if (transports_[motors_[i].bus]->send(exit_frames_[i])) {
      ++stats_.frames_sent;
    } else {
      ++stats_.send_failures;
    }
  }
}

}  // namespace rpc::can
