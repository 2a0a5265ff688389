#include "rpc/hw_bridge/emulated_robot.hpp"

#include "rpc/config/config.hpp"

namespace rpc::hw_bridge {

using rpc::can::MotorPlantInput;
using rpc::can::MotorPlantOutput;

EmulatedRobot::EmulatedRobot(const EmulatorConfig& cfg, JointLayout layout)
    : app_(cfg.sim),
      layout_(std::move(layout)),
      temperature_(static_cast<std::uint8_t>(cfg.temperature)) {
  const auto& names = app_.backend().joint_names();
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
  const auto n = static_cast<std::size_t>(layout_.num_joints());
  cmd_.num_joints = static_cast<int16_t>(n);
  for (auto* v : {&cmd_.q_des, &cmd_.qd_des, &cmd_.kp, &cmd_.kd, &cmd_.tau_ff}) v->assign(n, 0.0);
  cmd_.mode = rpc::joint_command_t::MODE_RUN;
}

MotorPlantOutput EmulatedRobot::on_frame(std::size_t m, const MotorPlantInput& in) {
  if (got_[m]) step();  // this motor's next round began: close the current one
  in_[m] = in;
  got_[m] = 1;
  ++got_count_;
  const auto j = static_cast<Eigen::Index>(layout_.joint_of_motor[m]);
  const auto& core = app_.core();
  rpc::can::JointState js{core.q()[j], core.qd()[j], core.applied_tau()[j]};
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
    const auto j = static_cast<std::size_t>(layout_.joint_of_motor[m]);
    const MotorPlantInput& in = in_[m];
    rpc::can::JointCommand jc;
    if (in.enabled)
      jc = maps_[m].toJoint(rpc::can::MotorCommand{in.q_des, in.qd_des, in.kp, in.kd, in.tau_ff});
    cmd_.q_des[j] = in.enabled ? jc.q : app_.core().q()[static_cast<Eigen::Index>(j)];
    cmd_.qd_des[j] = jc.qd;
    cmd_.kp[j] = jc.kp;
    cmd_.kd[j] = jc.kd;
    cmd_.tau_ff[j] = jc.tau_ff;
    last_round_[m] = in;
    got_[m] = 0;
  }
  got_count_ = 0;
  cmd_.utime = app_.utime();
  cmd_.seq = app_.seq();
  app_.core().accept_command(cmd_);
  app_.tick();
  ++rounds_;
}

}  // namespace rpc::hw_bridge
