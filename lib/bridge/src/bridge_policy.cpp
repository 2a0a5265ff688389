#include "rpc/bridge/bridge_policy.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rpc::bridge {

const char* to_string(CommandVerdict v) {
  switch (v) {
    case CommandVerdict::kAccepted: return "accepted";
    case CommandVerdict::kWrongSize: return "wrong joint count";
    case CommandVerdict::kNonFinite: return "NaN/Inf";
    case CommandVerdict::kNegativeGain: return "negative gain";
    case CommandVerdict::kStale: return "older than the last accepted command";
    case CommandVerdict::kCount: break;
  }
  return "?";
}

const char* to_string(ModeReason r) {
  switch (r) {
    case ModeReason::kNone: return "";
    case ModeReason::kNoCommand: return "no command yet";
    case ModeReason::kTimeout: return "commands lost";
    case ModeReason::kCommanded: return "commanded";
    case ModeReason::kEstop: return "e-stop engaged";
    case ModeReason::kFault: return "device fault";
    case ModeReason::kHold: return "command timeout";
    case ModeReason::kShutdown: return "stopping";
  }
  return "?";
}

BridgePolicy::BridgePolicy(const BridgeSettings& settings, const JointLimits& limits) : s_(settings), lim_(limits) {
  const Eigen::Index n = s_.damping_kd.size();
  if (lim_.q_min.size() != n || lim_.q_max.size() != n || lim_.qd_max.size() != n || lim_.effort_max.size() != n) {
    throw std::invalid_argument("BridgePolicy: " + std::to_string(n) + " damping gains but limits of another size");
  }
  cmd_.resize(static_cast<int>(n));
  targets_.resize(static_cast<int>(n));
}

int64_t BridgePolicy::rejected_total() const {
  int64_t t = 0;
  for (int64_t r : rejected_) t += r;
  return t;
}

CommandVerdict BridgePolicy::accept(const rpc::interface::JointCommand& c) {
  CommandVerdict v = CommandVerdict::kAccepted;
  if (c.num_joints() != num_joints() || c.qd_des.size() != c.q_des.size() || c.kp.size() != c.q_des.size() ||
      c.kd.size() != c.q_des.size() || c.tau_ff.size() != c.q_des.size()) {
    v = CommandVerdict::kWrongSize;
  } else if (!c.q_des.allFinite() || !c.qd_des.allFinite() || !c.kp.allFinite() || !c.kd.allFinite() ||
             !c.tau_ff.allFinite()) {
    v = CommandVerdict::kNonFinite;
  } else if ((c.kp.array() < 0.0).any() || (c.kd.array() < 0.0).any()) {
    v = CommandVerdict::kNegativeGain;
  } else if (have_ && c.utime < cmd_.utime) {
    v = CommandVerdict::kStale;
  }
  if (v != CommandVerdict::kAccepted) {
    ++rejected_[static_cast<std::size_t>(v)];
    return v;
  }
  cmd_.utime = c.utime;
  cmd_.seq = c.seq;
  cmd_.damping = c.damping;
  bool clamped = false;
  for (int j = 0; j < num_joints(); ++j) {
    const double q = std::clamp(c.q_des[j], lim_.q_min[j], lim_.q_max[j]);
    double qd = c.qd_des[j];
    if (lim_.qd_max[j] > 0.0) qd = std::clamp(qd, -lim_.qd_max[j], lim_.qd_max[j]);
    const double tau = std::clamp(c.tau_ff[j], -lim_.effort_max[j], lim_.effort_max[j]);
    clamped = clamped || q != c.q_des[j] || qd != c.qd_des[j] || tau != c.tau_ff[j];
    cmd_.q_des[j] = q;
    cmd_.qd_des[j] = qd;
    cmd_.tau_ff[j] = tau;
  }
  cmd_.kp = c.kp;
  cmd_.kd = c.kd;
  if (clamped) ++clamped_;
  have_ = true;
  ++accepted_;
  return v;
}

void BridgePolicy::set_estop(bool engaged) {
  if (estop_ && !engaged) have_ = false;  // a fresh command is needed after a release
  estop_ = engaged;
}

void BridgePolicy::damping(const Eigen::VectorXd& q_measured) {
  targets_.q_des = q_measured;
  targets_.qd_des.setZero();
  targets_.kp.setZero();
  targets_.kd = s_.damping_kd;
  targets_.tau_ff.setZero();
}

const JointTargets& BridgePolicy::decide(int64_t now, const Eigen::VectorXd& q_measured, bool device_fault) {
  const BridgeMode before = mode_;
  const double age = have_ ? static_cast<double>(now - cmd_.utime) * 1e-6 : 0.0;
  if (device_fault) {
    mode_ = BridgeMode::kFault;
    reason_ = ModeReason::kFault;
  } else if (estop_) {
    mode_ = BridgeMode::kEstop;
    reason_ = ModeReason::kEstop;
  } else if (shutdown_) {
    mode_ = BridgeMode::kDamping;
    reason_ = ModeReason::kShutdown;
  } else if (!have_) {
    mode_ = BridgeMode::kDamping;
    reason_ = ModeReason::kNoCommand;
  } else if (age > s_.command_timeout_s + s_.hold_time_s) {
    mode_ = BridgeMode::kDamping;
    reason_ = ModeReason::kTimeout;
  } else if (age > s_.command_timeout_s) {
    mode_ = BridgeMode::kHold;
    reason_ = ModeReason::kHold;
  } else if (cmd_.damping) {
    mode_ = BridgeMode::kDamping;
    reason_ = ModeReason::kCommanded;
  } else {
    mode_ = BridgeMode::kNormal;
    reason_ = ModeReason::kNone;
  }
  if (before == BridgeMode::kNormal && mode_ != BridgeMode::kNormal) ++safety_entries_;
  if (before != BridgeMode::kHold && mode_ == BridgeMode::kHold) ++hold_entries_;
  if (mode_ == BridgeMode::kNormal && before != BridgeMode::kNormal && before != BridgeMode::kHold) normal_since_ = now;
  switch (mode_) {
    case BridgeMode::kNormal: {
      const double a = s_.gain_ramp_time_s > 0.0
                           ? std::clamp(static_cast<double>(now - normal_since_) * 1e-6 / s_.gain_ramp_time_s, 0.0, 1.0)
                           : 1.0;
      targets_.q_des = cmd_.q_des;
      targets_.qd_des = a * cmd_.qd_des;
      targets_.kp = a * cmd_.kp;
      targets_.kd = (1.0 - a) * s_.damping_kd + a * cmd_.kd;
      targets_.tau_ff = a * cmd_.tau_ff;
      break;
    }
    case BridgeMode::kHold:
      targets_.q_des = cmd_.q_des;
      targets_.qd_des.setZero();
      targets_.kp = cmd_.kp;
      targets_.kd = cmd_.kd;
      targets_.tau_ff = cmd_.tau_ff;
      break;
    default:
      damping(q_measured);
      break;
  }
  return targets_;
}

const char* BridgePolicy::describe() const {
  switch (mode_) {
    case BridgeMode::kNormal: return "normal";
    case BridgeMode::kHold: return "hold: command timeout, holding the last command";
    case BridgeMode::kEstop: return "damping: e-stop engaged";
    case BridgeMode::kFault: return "damping: device fault";
    default: break;
  }
  switch (reason_) {
    case ModeReason::kNoCommand: return "damping: no command yet";
    case ModeReason::kTimeout: return "damping: commands lost (timeout)";
    case ModeReason::kCommanded: return "damping: commanded";
    case ModeReason::kShutdown: return "damping: the bridge is stopping";
    default: return "damping";
  }
}

}  // namespace rpc::bridge
