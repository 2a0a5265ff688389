#include "rpc/wbc/internal_force_projection.hpp"

#include <cmath>
#include <stdexcept>

namespace rpc::wbc {

InternalForceProjection::InternalForceProjection(const Actuation& actuation, int num_internal)
    : act_(actuation), ni_(num_internal), lu_(num_internal) {
  if (num_internal != actuation.num_passive()) {
    throw std::invalid_argument(
        "rpc::wbc::InternalForceProjection: the internal constraints (total dim " +
        std::to_string(num_internal) + ") must match the passive joints (" +
        std::to_string(actuation.num_passive()) + ")");
  }
  P_ = Eigen::MatrixXd::Zero(ni_, ni_);
  rhs_ = Eigen::VectorXd::Zero(ni_);
  tmp_ = Eigen::VectorXd::Zero(actuation.nv());
  W_ = Eigen::MatrixXd::Zero(ni_, actuation.nv());
  Sp_ = Eigen::MatrixXd::Zero(ni_, actuation.nv());
  for (int k = 0; k < ni_; ++k) Sp_(k, actuation.passive_v()[k]) = 1.0;
}

bool InternalForceProjection::factorize(const Eigen::MatrixXd& J_int) {
  const auto& pv = act_.passive_v();
  for (int k = 0; k < ni_; ++k) P_.col(k) = J_int.col(pv[k]);
  // lu of P^T: P^T lambda = S_p tau_full
  lu_.compute(P_.transpose());
  const double det = lu_.determinant();
  return std::isfinite(det) && std::abs(det) > 1e-12;
}

bool InternalForceProjection::compute(const Eigen::MatrixXd& J_int, const Eigen::VectorXd& tau_full,
                                      Eigen::VectorXd& lambda, Eigen::VectorXd& tau_a) {
  bool ok = true;
  tmp_ = tau_full;
  if (ni_ > 0) {
    ok = factorize(J_int);
    const auto& pv = act_.passive_v();
    for (int k = 0; k < ni_; ++k) rhs_(k) = tau_full(pv[k]);
    if (ok) {
      lambda.noalias() = lu_.solve(rhs_);
    } else {
      lambda.setZero();
    }
    tmp_.noalias() -= J_int.transpose() * lambda;
  }
  const auto& av = act_.actuated_v();
  for (int k = 0; k < act_.num_actuated(); ++k) tau_a(k) = tmp_(av[k]);
  return ok;
}

bool InternalForceProjection::torque_map(const Eigen::MatrixXd& J_int, Eigen::MatrixXd& T) {
  T.setZero();
  const auto& av = act_.actuated_v();
  for (int k = 0; k < act_.num_actuated(); ++k) T(k, av[k]) = 1.0;
  if (ni_ == 0) return true;
  const bool ok = factorize(J_int);
  if (!ok) return false;
  // W = P^{-T} S_p ;  T -= S_a J_int^T W
  W_.noalias() = lu_.solve(Sp_);
  for (int k = 0; k < act_.num_actuated(); ++k) {
    T.row(k).noalias() -= J_int.col(av[k]).transpose() * W_;
  }
  return true;
}

}  // namespace rpc::wbc
