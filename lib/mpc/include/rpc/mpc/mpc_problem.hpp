// Per-call input of ConvexMpc: initial state, reference, contact schedule, contact points,
// inertias and weights over the horizon. Sized once from an MpcConfig (the constructor is
// the only allocation); the caller (or the fill_* helpers in reference.hpp, GaitTable,
// InertiaPredictor, LocomotionMpc) overwrites the fields before every ConvexMpc::update().
//
// Indexing: step k = 0..N-1 acts on [t_k, t_k + dt), t_k = time + k dt; state x_k at t_k.
//   x_ref.col(k - 1), state_weight.col(k - 1): reference / diagonal weight of x_k, k = 1..N
//   contact(k, c), contact_pos.col(k nc + c), contact_rot[k nc + c], input_weight.col(k nc + c),
//   input_ref.col(k nc + c): schedule (stance = true), contact point (world) [m], contact
//     orientation R_WC, diagonal weight R_kc and reference u_ref,kc of u_kc = [f; m] (cost
//     1/2 (u - u_ref)' R (u - u_ref); moment parts unused for point contacts). u_ref = 0
//     regularises towards zero force (Di Carlo); fill_weight_sharing() towards m|g| shared
//     equally by the stance contacts, which leaves standing forces unbiased.
//   inertia[k], k = 0..N: world-frame inertia about the CoM during step k (inertia[N] is the
//     inertia after the last step, used for the momentum map of step N-1)
// The yaw used to linearise step k is yaw(k) = x0 yaw for k = 0, x_ref yaw of x_k otherwise.
// x0's omega is the world angular velocity (VI-MPC: the average angular velocity I_g^-1 k_G).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "rpc/mpc/mpc_config.hpp"
#include "rpc/mpc/srbd.hpp"

namespace rpc::mpc {

struct MpcProblem {
  explicit MpcProblem(const MpcConfig& config);

  int horizon() const { return N_; }
  int num_contacts() const { return nc_; }
  double dt() const { return dt_; }

  bool contact(int k, int c) const { return in_contact_[idx(k, c)] != 0; }
  void set_contact(int k, int c, bool stance) { in_contact_[idx(k, c)] = stance ? 1 : 0; }
  double yaw(int k) const { return k == 0 ? x0(kTheta + 2) : x_ref(kTheta + 2, k - 1); }
  int idx(int k, int c) const { return k * nc_ + c; }

  double time = 0.0;  ///< robot time of x0 [s] (the warm start shifts by (time - t_prev)/dt)
  Vector12d x0 = Vector12d::Zero();
  Eigen::Matrix<double, 12, Eigen::Dynamic> x_ref;
  Eigen::Matrix<double, 12, Eigen::Dynamic> state_weight;
  Eigen::Matrix<double, 6, Eigen::Dynamic> input_weight;
  Eigen::Matrix<double, 6, Eigen::Dynamic> input_ref;
  Eigen::Matrix<double, 3, Eigen::Dynamic> contact_pos;
  std::vector<Eigen::Matrix3d> contact_rot;
  std::vector<Eigen::Matrix3d> inertia;

 private:
  int N_, nc_;
  double dt_;
  std::vector<std::uint8_t> in_contact_;
};

/// state_weight = config.state_weight (last column times terminal_weight_scale),
/// input_weight = config.input_weight.
void fill_default_weights(const MpcConfig& config, MpcProblem& problem);

/// input_ref: for every step, the stance contacts share the weight m |g| equally along -g
/// (zero moment, zero for swing contacts). Call after the schedule is set. Allocation-free.
void fill_weight_sharing(const MpcConfig& config, MpcProblem& problem);

}  // namespace rpc::mpc
