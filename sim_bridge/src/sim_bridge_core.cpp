#include "rpc/sim_bridge/sim_bridge_core.hpp"

#include <cmath>
#include <stdexcept>

namespace rpc::sim_bridge {

const char* to_string(BridgeMode mode) {
  switch (mode) {
    case BridgeMode::kNoCommand: return "damping: no command yet";
    case BridgeMode::kNormal: return "normal";
    case BridgeMode::kTimeout: return "damping: command timeout";
    case BridgeMode::kRejected: return "damping: command rejected (NaN/Inf or size)";
    case BridgeMode::kCommandedDamping: return "damping: commanded";
    case BridgeMode::kEstop: return "damping: e-stop engaged";
  }
  return "?";
}

SimBridgeCore::SimBridgeCore(PhysicsBackend& backend, BridgeSettings settings)
    : backend_(backend), s_(std::move(settings)) {
  const int n = backend_.num_joints();
  if (s_.effort_limit.size() != n) {
    throw std::invalid_argument("SimBridgeCore: effort_limit has " + std::to_string(s_.effort_limit.size()) +
                                " entries, the robot has " + std::to_string(n) + " joints");
  }
  if (s_.substeps < 1) throw std::invalid_argument("SimBridgeCore: substeps must be >= 1");
  for (auto* v : {&q_des_, &qd_des_, &kp_, &kd_, &tau_ff_, &q_, &qd_, &tau_}) v->setZero(n);
  backend_.joint_state(q_, qd_);
}

bool SimBridgeCore::accept_command(const rpc::joint_command_t& cmd) {
  const int n = backend_.num_joints();
  bool ok = cmd.num_joints == n && static_cast<int>(cmd.q_des.size()) == n;
  for (int i = 0; ok && i < n; ++i) {
    const double v[5] = {cmd.q_des[i], cmd.qd_des[i], cmd.kp[i], cmd.kd[i], cmd.tau_ff[i]};
    for (double x : v) ok = ok && std::isfinite(x);
  }
  if (!ok) {
    ++rejected_;
    rejected_latched_ = true;
    return false;
  }
  for (int i = 0; i < n; ++i) {
    q_des_[i] = cmd.q_des[i];
    qd_des_[i] = cmd.qd_des[i];
    kp_[i] = cmd.kp[i];
    kd_[i] = cmd.kd[i];
    tau_ff_[i] = cmd.tau_ff[i];
  }
  cmd_utime_ = cmd.utime;
  last_seq_ = cmd.seq;
  commanded_damping_ = cmd.mode == rpc::joint_command_t::MODE_DAMPING;
  have_command_ = true;
  rejected_latched_ = false;
  ++accepted_;
  return true;
}

void SimBridgeCore::set_estop(bool engaged) { estop_ = engaged; }

BridgeMode SimBridgeCore::decide_mode(int64_t now_utime) const {
  if (estop_) return BridgeMode::kEstop;
  if (rejected_latched_) return BridgeMode::kRejected;
  if (!have_command_) return BridgeMode::kNoCommand;
  if (static_cast<double>(now_utime - cmd_utime_) * 1e-6 > s_.command_timeout_s) return BridgeMode::kTimeout;
  if (commanded_damping_) return BridgeMode::kCommandedDamping;
  return BridgeMode::kNormal;
}

void SimBridgeCore::compute_tau(BridgeMode mode) {
  if (mode == BridgeMode::kNormal) {
    tau_ = tau_ff_ + kp_.cwiseProduct(q_des_ - q_) + kd_.cwiseProduct(qd_des_ - qd_);
  } else {
    tau_ = -s_.damping_kd * qd_;
  }
  tau_ = tau_.cwiseMax(-s_.effort_limit).cwiseMin(s_.effort_limit);
}

void SimBridgeCore::tick(int64_t now_utime) {
  const BridgeMode mode = decide_mode(now_utime);
  if (mode != BridgeMode::kNormal && mode_ == BridgeMode::kNormal) ++damping_entries_;
  mode_ = mode;
  for (int k = 0; k < s_.substeps; ++k) {
    backend_.joint_state(q_, qd_);
    compute_tau(mode);
    backend_.step(tau_);
  }
  backend_.joint_state(q_, qd_);
}

}  // namespace rpc::sim_bridge
