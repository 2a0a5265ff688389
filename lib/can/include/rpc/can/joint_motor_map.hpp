// Joint space <-> motor space conversion for one motor (direction sign, offset, gear ratio).
//
// Convention (g = gear_ratio > 0, s = direction in {+1,-1}, o = offset in motor rad):
//   q_m   = s * g * q_j + o          q_j   = s * (q_m - o) / g
//   qd_m  = s * g * qd_j             qd_j  = s * qd_m / g
//   tau_m = s * tau_j / g            tau_j = s * g * tau_m
//   kp_m  = kp_j / g^2               kd_m  = kd_j / g^2
// The gain scaling keeps the joint-side impedance: tau_j = g*s*kp_m*(q_m_des - q_m)
//   = g^2 * kp_m * (q_j_des - q_j). Motor positions are in the multi-turn (unwrapped) frame.
// The motor reply's current field is converted with torque_per_reply_unit first.
//
// Real-time safety: all methods allocation-free and noexcept.
#pragma once

#include "rpc/can/mit_protocol.hpp"
#include "rpc/can/motor_config.hpp"

namespace rpc::can {

/// Joint-side impedance command (rad, rad/s, N·m, N·m/rad, N·m·s/rad).
struct JointCommand {
  double q = 0.0;
  double qd = 0.0;
  double tau_ff = 0.0;
  double kp = 0.0;
  double kd = 0.0;
};

/// Joint-side measured state.
struct JointState {
  double q = 0.0;    ///< rad
  double qd = 0.0;   ///< rad/s
  double tau = 0.0;  ///< N·m
};

class JointMotorMap {
 public:
  /// Precondition: gear_ratio > 0, direction = ±1 (validated by the config loader).
  explicit JointMotorMap(const MotorConfig& cfg) noexcept;

  /// Joint command -> motor command; p_des is in the multi-turn motor frame.
  MotorCommand toMotor(const JointCommand& j) const noexcept;
  /// Motor command (multi-turn frame) -> joint command.
  JointCommand toJoint(const MotorCommand& m) const noexcept;
  /// Motor state (multi-turn position, velocity, reply current field) -> joint state.
  JointState stateToJoint(double q_m, double qd_m, double current) const noexcept;
  /// Joint state -> motor (multi-turn position, velocity, torque in N·m); for emulators/tests.
  void stateToMotor(const JointState& j, double& q_m, double& qd_m, double& tau_m) const noexcept;

  double motorPosition(double q_joint) const noexcept { return s_ * g_ * q_joint + offset_; }
  double jointPosition(double q_motor) const noexcept { return s_ * (q_motor - offset_) / g_; }

 private:
  double s_;
  double g_;
  double offset_;
  double torque_per_unit_;
};

}  // namespace rpc::can
