#include "rpc/hw_bridge/emulated_robot.hpp"

#include <cmath>

#include "rpc/config/config.hpp"

namespace rpc::hw_bridge {

using rpc::can::MotorPlantInput;
using rpc::can::MotorPlantOutput;

EmulatedRobot::EmulatedRobot(const EmulatorConfig& cfg, JointLayout layout)
    : sim_(cfg.sim),
      period_us_(static_cast<int64_t>(std::llround(cfg.bridge.description.servo_dt * 1e6))),
      layout_(std::move(layout)),
      temperature_(static_cast<std::uint8_t>(cfg.temperature)) {
  const auto& names = sim_.backend().joint_names();
  if (names != layout_.joint_names) {
    throw rpc::config::ConfigError(
        cfg.file + ": sim_config: the simulated joints differ from the URDF order");
  }
  for (const auto& m : cfg.bridge.can.motors) {
    maps_.emplace_back(m);
    torque_per_unit_.push_back(m.torque_per_reply_unit);
  }
  in_.resize(maps_.size());
  last_round_.resize(maps_.size());
  got_.assign(maps_.size(), 0);
  targets_.resize(layout_.num_joints());
}

MotorPlantOutput EmulatedRobot::on_frame(std::size_t m, const MotorPlantInput& in) {
  if (got_[m]) step();  // this motor's next round began: close the current one
  in_[m] = in;
  got_[m] = 1;
  ++got_count_;
  const auto j = static_cast<Eigen::Index>(layout_.joint_of_motor[m]);
  rpc::can::JointState js{sim_.q()[j], sim_.qd()[j], sim_.applied_tau()[j]};
  MotorPlantOutput out;
  double tau_m = 0.0;
  maps_[m].stateToMotor(js, out.q, out.qd, tau_m);
  out.tau = tau_m / torque_per_unit_[m];
  out.temperature = temperature_;
  return out;
}

bool EmulatedRobot::step_if_round_complete() {
  if (got_count_ < maps_.size()) return false;
  step();
  return true;
}

void EmulatedRobot::step() {
  for (std::size_t m = 0; m < maps_.size(); ++m) {
    const auto j = static_cast<Eigen::Index>(layout_.joint_of_motor[m]);
    const MotorPlantInput& in = in_[m];
    rpc::can::JointCommand jc;
    if (in.enabled)
      jc = maps_[m].toJoint(rpc::can::MotorCommand{in.q_des, in.qd_des, in.kp, in.kd, in.tau_ff});
    targets_.q_des[j] = in.enabled ? jc.q : sim_.q()[j];
    targets_.qd_des[j] = jc.qd;
    targets_.kp[j] = jc.kp;
    targets_.kd[j] = jc.kd;
    targets_.tau_ff[j] = jc.tau_ff;
    last_round_[m] = in;
    got_[m] = 0;
  }
  got_count_ = 0;
  sim_.step(targets_, utime_);
  ++seq_;
  utime_ = (seq_ - 1) * period_us_;
  ++rounds_;
  if (after_step_) after_step_();
}

}  // namespace rpc::hw_bridge
