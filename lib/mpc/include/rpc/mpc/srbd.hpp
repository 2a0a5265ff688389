// Single-rigid-body dynamics (SRBD) of a legged robot and its discretisation for the convex
// MPC (Di Carlo, Wensing, Katz, Bledt, Kim, "Dynamic Locomotion in the MIT Cheetah 3 Through
// Convex Model-Predictive Control", IROS 2018, Sec. IV "Simplified Robot Dynamics" and
// Sec. V "Model Predictive Control Formulation").
//
// State (12, world frame):  x = [Theta; p; omega; v]
//   Theta = (roll, pitch, yaw) Z-Y-X Euler angles of the base, R_WB = Rz(yaw) Ry(pitch) Rx(roll)
//   p     = centre of mass [m],  omega = angular velocity [rad/s],  v = CoM velocity [m/s]
// Input per step: the net wrench about the CoM w = [F; tau] = sum_c [f_c; r_c x f_c + m_c],
//   r_c = p_c - p (contact point relative to the CoM, world), f_c force, m_c moment (surface
//   contacts only). Gravity g_W is an affine term (not a state).
// Continuous nonlinear model (Di Carlo Sec. IV):
//   pddot = F / m + g_W,   d/dt (I_W omega) = tau,   Rdot_WB = [omega]x R_WB.
// Approximations (Di Carlo Sec. IV, small roll and pitch):
//   Thetadot ~= Rz(yaw)^T omega,            (Euler-rate map linearised about roll = pitch = 0)
//   I_W ~= Rz(yaw) I_B Rz(yaw)^T             (fixed-inertia MPC; VI-MPC passes its own I_W,k)
// with yaw taken from the reference trajectory at each step (yaw_k), so that the model is
// linear time-varying.
// Discretisation (step k, duration dt, ZOH of the wrench, this project's choice): on
// [t_k, t_k+1) the inertia is I_k, so omega is affine in time; at t_k+1 the inertia switches to
// I_k+1 with the angular momentum I omega conserved:
//   Theta_k+1 = Theta_k + dt E_k omega_k + dt^2/2 E_k I_k^-1 tau_k,      E_k = Rz(yaw_k)^T
//   omega_k+1 = I_k+1^-1 (I_k omega_k + dt tau_k)
//   p_k+1     = p_k + dt v_k + dt^2/(2m) F_k + dt^2/2 g_W
//   v_k+1     = v_k + dt/m F_k + dt g_W
// Exact for the linearised model (the continuous A_c is nilpotent: exp(A_c dt) = I + A_c dt).
// With I_k+1 = I_k this is Di Carlo's model (d/dt(I omega) ~= I omegadot). The rotational
// (Theta, omega) and translational (p, v) parts are decoupled; the translational part is one
// double integrator per axis. ConvexMpc exploits both (see condensed_mpc_qp.hpp).
// Real-time safety: everything here is allocation-free.
#pragma once

#include <Eigen/Dense>

namespace rpc::mpc {

using Vector12d = Eigen::Matrix<double, 12, 1>;
using Matrix12d = Eigen::Matrix<double, 12, 12>;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Matrix63d = Eigen::Matrix<double, 6, 3>;

/// Offsets of the state blocks in x (each block is 3 long).
enum StateBlock : int { kTheta = 0, kPos = 3, kOmega = 6, kVel = 9 };
constexpr int kStateDim = 12;

/// R_WB = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d rotation_from_rpy(const Eigen::Vector3d& rpy);
/// Inverse of rotation_from_rpy (pitch in [-pi/2, pi/2]).
Eigen::Vector3d rpy_from_rotation(const Eigen::Matrix3d& R_WB);
/// Rotation about world z.
Eigen::Matrix3d rotation_z(double yaw);
/// Cross-product matrix: skew(r) x = r x x.
Eigen::Matrix3d skew(const Eigen::Vector3d& r);

/// One step of the rotational part, s = [Theta; omega]: s_k+1 = A s_k + B tau_k.
struct RotationalStep {
  Matrix6d A;
  Matrix63d B;
};

/// Builds the rotational step for yaw_k with inertias I_k (during the step) and I_next (after),
/// both world-frame, about the CoM, symmetric positive definite.
void rotational_step(double dt, double yaw_k, const Eigen::Matrix3d& I_k,
                     const Eigen::Matrix3d& I_next, RotationalStep& out);
/// The same with the inverses precomputed (I_k_inv = I_k^-1, I_next_inv = I_next^-1).
void rotational_step(double dt, double yaw_k, const Eigen::Matrix3d& I_k,
                     const Eigen::Matrix3d& I_k_inv, const Eigen::Matrix3d& I_next_inv,
                     RotationalStep& out);

/// Dense 12-state form of one step: x_k+1 = A x_k + B w_k + c (w = [F; tau], 12 x 6 B).
/// Not used by the solver (which works on the decoupled blocks); for tests and documentation.
struct DenseStep {
  Matrix12d A;
  Eigen::Matrix<double, 12, 6> B;
  Vector12d c;
};
void dense_step(double dt, double mass, const Eigen::Vector3d& gravity_W, double yaw_k,
                const Eigen::Matrix3d& I_k, const Eigen::Matrix3d& I_next, DenseStep& out);

}  // namespace rpc::mpc
