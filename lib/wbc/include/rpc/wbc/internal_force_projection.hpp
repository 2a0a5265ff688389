// InternalForceProjection: torques of the actuated joints from a generalized
// force, with the internal-constraint force eliminated so that passive joints
// carry zero torque.
//
// Full dynamics (v-space, nv rows):
//   M qddot + nle = S_a^T tau_a + Jc^T F + J_int^T lambda
// Given tau_full = M qddot + nle - Jc^T F (nv), the passive rows S_p must satisfy
//   S_p tau_full = S_p J_int^T lambda = P^T lambda,   P = J_int S_p^T  (ni x np),
// which fixes lambda = P^{-T} S_p tau_full (P square, invertible), and then
//   tau_a = S_a (tau_full - J_int^T lambda)    (= T tau_full, T = S_a - S_a J_int^T P^{-T} S_p).
// For the rolling knee (J_int = e_prox - e_dist, proximal passive) this gives
// lambda = tau_full[prox] and tau_dist = tau_full[dist] + tau_full[prox]: the distal
// motor carries the torque of both coupled joints. The floating-base rows are not
// touched (internal constraints have zero floating-base columns), so the WBCs
// impose S_f tau_full = 0 as their dynamics equality.
// Precondition (checked in the constructor): number of passive joints == total
// internal-constraint dimension. Real-time safety: compute()/torque_map() never
// allocate.
#pragma once

#include <Eigen/Dense>

#include "rpc/wbc/actuation.hpp"

namespace rpc::wbc {

class InternalForceProjection {
 public:
  /// Throws std::invalid_argument when num_internal != actuation.num_passive().
  InternalForceProjection(const Actuation& actuation, int num_internal);

  /// J_int: ni x nv, tau_full: nv. Writes lambda (ni) and tau_a (na).
  /// Returns false when P is singular (then lambda = 0).
  bool compute(const Eigen::MatrixXd& J_int, const Eigen::VectorXd& tau_full,
               Eigen::VectorXd& lambda, Eigen::VectorXd& tau_a);

  /// T (na x nv) with tau_a = T tau_full. Returns false when P is singular.
  bool torque_map(const Eigen::MatrixXd& J_int, Eigen::MatrixXd& T);

 private:
  bool factorize(const Eigen::MatrixXd& J_int);

  const Actuation& act_;
  int ni_;
  Eigen::MatrixXd P_;  // ni x np
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  Eigen::VectorXd rhs_, tmp_;  // np, nv
  Eigen::MatrixXd W_;          // np x nv: P^{-T} S_p
  Eigen::MatrixXd Sp_;         // np x nv: passive selection
};

}  // namespace rpc::wbc
