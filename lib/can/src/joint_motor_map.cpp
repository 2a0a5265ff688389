#include "rpc/can/joint_motor_map.hpp"

namespace rpc::can {

JointMotorMap::JointMotorMap(const MotorConfig& cfg) noexcept
    : s_(cfg.direction < 0 ? -1.0 : 1.0),
      g_(cfg.gear_ratio),
      offset_(cfg.offset),
      torque_per_unit_(cfg.torque_per_reply_unit) {}

MotorCommand JointMotorMap::toMotor(const JointCommand& j) const noexcept {
  MotorCommand m;
  m.p_des = motorPosition(j.q);
  m.v_des = s_ * g_ * j.qd;
  m.t_ff = s_ * j.tau_ff / g_;
  m.kp = j.kp / (g_ * g_);
  m.kd = j.kd / (g_ * g_);
  return m;
}

JointCommand JointMotorMap::toJoint(const MotorCommand& m) const noexcept {
  JointCommand j;
  j.q = jointPosition(m.p_des);
  j.qd = s_ * m.v_des / g_;
  j.tau_ff = s_ * g_ * m.t_ff;
  j.kp = m.kp * g_ * g_;
  j.kd = m.kd * g_ * g_;
  return j;
}

JointState JointMotorMap::stateToJoint(double q_m, double qd_m, double current) const noexcept {
  JointState j;
  j.q = jointPosition(q_m);
  j.qd = s_ * qd_m / g_;
  j.tau = s_ * g_ * current * torque_per_unit_;
  return j;
}

void JointMotorMap::stateToMotor(const JointState& j, double& q_m, double& qd_m,
                                 double& tau_m) const noexcept {
  q_m = motorPosition(j.q);
  qd_m = s_ * g_ * j.qd;
  tau_m = s_ * j.tau / g_;
}

}  // namespace rpc::can
