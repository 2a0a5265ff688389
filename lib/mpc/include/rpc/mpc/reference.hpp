// Reference trajectory and fixed-inertia helpers for MpcProblem.
//
// fill_velocity_reference: a velocity command (vx, vy in the heading frame, i.e. the base's
// yaw frame, and a yaw rate) turned into x_ref for x_1..x_N, starting from problem.x0:
//   yaw_k = yaw_0 + yaw_rate k dt,   roll_k = pitch_k = 0
//   v_k   = Rz(yaw_k) [vx, vy, 0],    omega_k = [0, 0, yaw_rate]
//   p_k   = p_0 + D(k dt), p_k.z = height, with the exact displacement of a constant
//           heading-frame velocity under a constant yaw rate
//           D(tau) = int_0^tau Rz(yaw_0 + yaw_rate s) ds [vx, vy, 0]   (heading_displacement)
// (position starts at the measured CoM every call: the MPC tracks velocity, not a stored
// path; a planner that wants position tracking writes x_ref itself).
// fill_fixed_inertia: the Di Carlo inertia I_W,k = Rz(yaw(k)) I_B Rz(yaw(k))' for k = 0..N.
// Both are allocation-free.
#pragma once

#include <Eigen/Core>

#include "rpc/mpc/mpc_problem.hpp"

namespace rpc::mpc {

struct VelocityCommand {
  double vx = 0.0;        ///< forward speed in the heading frame [m/s]
  double vy = 0.0;        ///< lateral speed in the heading frame [m/s]
  double yaw_rate = 0.0;  ///< [rad/s]
};

void fill_velocity_reference(const VelocityCommand& command, double height, MpcProblem& problem);

/// D(tau) above (world xy; z = 0).
Eigen::Vector3d heading_displacement(const VelocityCommand& command, double yaw0, double tau);

void fill_fixed_inertia(const Eigen::Matrix3d& body_inertia, MpcProblem& problem);

}  // namespace rpc::mpc
