#include "rpc/hw_bridge/hw_bridge_core.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "rpc/runtime/clock.hpp"

namespace rpc::hw_bridge {

using rpc::can::CommandMode;
using rpc::can::JointCommand;

HwBridgeCore::HwBridgeCore(const HwBridgeConfig& cfg, JointLayout layout,
                           const std::vector<rpc::can::CanTransport*>& transports)
    : cfg_(cfg),
      layout_(std::move(layout)),
      bus_(cfg.can, transports),
      cmd_(cfg.can.motors.size()) {
  imu_.quat[0] = 1.0;
  imu_.accel[2] = 9.81;
  foot_wrench_.assign(static_cast<std::size_t>(6 * cfg.num_feet), 0.0);
}

bool HwBridgeCore::start(int64_t now_us, int64_t timeout_us) {
  bus_.start(now_us);
  const int64_t end = rpc::runtime::mono_us() + timeout_us;
  auto all = [this] {
    for (std::size_t i = 0; i < bus_.size(); ++i) {
      if (!bus_.status(i).ever_replied) return false;
    }
    return true;
  };
  while (!all() && rpc::runtime::mono_us() < end) bus_.collectReplies(2000);
  return all();
}

std::string HwBridgeCore::missing_motors() const {
  std::string out;
  for (std::size_t i = 0; i < bus_.size(); ++i) {
    if (bus_.status(i).ever_replied) continue;
    const auto& m = bus_.motorConfig(i);
    out += (out.empty() ? "" : ", ") + m.joint + " (" + m.bus + " id " + std::to_string(m.can_id) +
           ")";
  }
  return out;
}

CommandResult HwBridgeCore::accept_command(const rpc::joint_command_t& c, int64_t now_us) {
  const auto n = static_cast<std::size_t>(layout_.num_joints());
  if (c.num_joints != layout_.num_joints() || c.q_des.size() != n || c.qd_des.size() != n ||
      c.kp.size() != n || c.kd.size() != n || c.tau_ff.size() != n) {
    ++rejected_size_;
    return CommandResult::kRejectedSize;
  }
  for (std::size_t j = 0; j < n; ++j) {
    if (!std::isfinite(c.q_des[j]) || !std::isfinite(c.qd_des[j]) || !std::isfinite(c.kp[j]) ||
        !std::isfinite(c.kd[j]) || !std::isfinite(c.tau_ff[j])) {
      ++rejected_nonfinite_;
      return CommandResult::kRejectedNonFinite;
    }
  }
  const bool damp = c.mode == rpc::joint_command_t::MODE_DAMPING;
  for (std::size_t i = 0; i < cmd_.size(); ++i) {
    const auto j = static_cast<std::size_t>(layout_.joint_of_motor[i]);
    JointCommand& m = cmd_[i];
    if (damp) {
      m = JointCommand{bus_.status(i).joint.q, 0.0, 0.0, 0.0, bus_.motorConfig(i).damping_kd};
    } else {
      m = JointCommand{c.q_des[j], c.qd_des[j], c.tau_ff[j], c.kp[j], c.kd[j]};
    }
  }
  return bus_.setCommand(cmd_.data(), cmd_.size(), now_us) ? CommandResult::kAccepted
                                                           : CommandResult::kRejectedByBus;
}

void HwBridgeCore::set_estop(bool engaged) {
  estop_ = engaged;
  apply_estop_input();
  if (!engaged && bus_.faults() == rpc::can::kFaultEstop && !imu_fault_) bus_.clearFaults();
}

void HwBridgeCore::apply_estop_input() { bus_.setEstop(estop_ || imu_fault_); }

void HwBridgeCore::on_imu(const rpc::imu_t& m, int64_t robot_now_us) {
  imu_ = m;
  imu_us_ = robot_now_us;
}

bool HwBridgeCore::on_foot_wrench(const rpc::sensors_t& m, int64_t robot_now_us) {
  if (m.num_feet != cfg_.num_feet ||
      m.foot_wrench.size() != static_cast<std::size_t>(cfg_.num_feet))
    return false;
  for (const auto& row : m.foot_wrench) {
    if (row.size() != 6) return false;
    for (double x : row) {
      if (!std::isfinite(x)) return false;
    }
  }
  for (std::size_t f = 0; f < m.foot_wrench.size(); ++f) {
    for (std::size_t k = 0; k < 6; ++k) foot_wrench_[6 * f + k] = m.foot_wrench[f][k];
  }
  foot_us_ = robot_now_us;
  return true;
}

void HwBridgeCore::check_foot_force(int64_t now_us) {
  if (!cfg_.foot_force.lcm) return;
  const bool stale =
      foot_us_ < 0 || static_cast<double>(now_us - foot_us_) * 1e-6 > cfg_.foot_force.timeout_s;
  if (stale) std::fill(foot_wrench_.begin(), foot_wrench_.end(), 0.0);
  foot_stale_ = stale;
}

void HwBridgeCore::check_imu(int64_t now_us) {
  if (cfg_.imu.source == ImuSource::kNone) return;
  imu_age_us_ = imu_us_ < 0 ? -1 : now_us - imu_us_;
  imu_stale_ = imu_us_ < 0 || static_cast<double>(imu_age_us_) * 1e-6 > cfg_.imu.timeout_s;
  if (imu_stale_ && cfg_.imu.stale_action == StaleAction::kFault && !imu_fault_) {
    imu_fault_ = true;
    apply_estop_input();
  }
}

void HwBridgeCore::tick(int64_t now_us, int reply_wait_us) {
  check_imu(now_us);
  check_foot_force(now_us);
  bus_.tick(now_us);
  if (reply_wait_us > 0) bus_.collectReplies(reply_wait_us);
}

int8_t HwBridgeCore::bridge_mode() const {
  const std::uint32_t f = bus_.faults();
  if (f == rpc::can::kFaultEstop && estop_ && !imu_fault_) return rpc::sensors_t::MODE_ESTOP;
  if (f != rpc::can::kFaultNone || imu_fault_) return rpc::sensors_t::MODE_FAULT;
  const CommandMode m = bus_.mode();
  if (m == CommandMode::kRamping || m == CommandMode::kActive) return rpc::sensors_t::MODE_NORMAL;
  return rpc::sensors_t::MODE_DAMPING;
}

void HwBridgeCore::fill_sensors(rpc::sensors_t& msg, int64_t utime, int64_t seq) const {
  const auto n = static_cast<std::size_t>(layout_.num_joints());
  msg.utime = utime;
  msg.seq = seq;
  msg.num_joints = static_cast<int16_t>(n);
  msg.q.resize(n);
  msg.qd.resize(n);
  msg.tau.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const int m = layout_.motor_of_joint[j];
    const int src =
        m >= 0 ? m : layout_.motor_of_joint[static_cast<std::size_t>(layout_.driver_of_joint[j])];
    const auto& s = bus_.status(static_cast<std::size_t>(src)).joint;
    msg.q[j] = s.q;
    msg.qd[j] = s.qd;
    msg.tau[j] = m >= 0 ? s.tau : 0.0;
  }
  for (int k = 0; k < 4; ++k) msg.imu_quat[k] = imu_.quat[k];
  for (int k = 0; k < 3; ++k) {
    msg.imu_gyro[k] = imu_.gyro[k];
    msg.imu_accel[k] = imu_.accel[k];
  }
  msg.num_feet = static_cast<int8_t>(cfg_.num_feet);
  msg.foot_wrench.resize(static_cast<std::size_t>(cfg_.num_feet));
  for (std::size_t f = 0; f < msg.foot_wrench.size(); ++f) {
    msg.foot_wrench[f].resize(6);
    for (std::size_t k = 0; k < 6; ++k) msg.foot_wrench[f][k] = foot_wrench_[6 * f + k];
  }
  msg.bridge_mode = bridge_mode();
}

std::string HwBridgeCore::describe_faults() const {
  std::string out;
  auto add = [&out](const std::string& s) { out += (out.empty() ? "" : "; ") + s; };
  const struct {
    std::uint32_t bit;
    const char* name;
  } kinds[] = {{rpc::can::kFaultMotorSilent, "silent"},
               {rpc::can::kFaultLimit, "limit"},
               {rpc::can::kFaultMotorError, "motor error"}};
  for (const auto& k : kinds) {
    std::string joints;
    for (std::size_t i = 0; i < bus_.size(); ++i) {
      if (bus_.status(i).faults & k.bit)
        joints += (joints.empty() ? "" : ", ") + bus_.motorConfig(i).joint;
    }
    if (!joints.empty())
      add(std::string("motor fault: ") + k.name + " (" + joints + "), every motor damping");
  }
  if (estop_) add("e-stop engaged: every motor damping");
  if (imu_fault_)
    add("IMU fault: no imu_t on " + cfg_.imu.channel + " within " +
        std::to_string(cfg_.imu.timeout_s) + " s, every motor damping");
  if (imu_stale_ && !imu_fault_) add("IMU stale on " + cfg_.imu.channel);
  if (foot_stale_) add("foot force stale on " + cfg_.foot_force.channel + ": foot_wrench zeros");
  if (out.empty() && bus_.mode() == CommandMode::kDamping)
    add("damping: no valid JOINT_COMMAND within command_timeout");
  return out;
}

}  // namespace rpc::hw_bridge
