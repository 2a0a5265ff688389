// The convex MPC as a dense QP over the stance-contact wrenches only (states eliminated,
// swing contacts removed from the decision vector).
//
// Cost (Di Carlo Sec. V, with time-varying diagonal weights):
//   J = sum_k=1..N 1/2 (x_k - x_ref,k)' Q_k (x_k - x_ref,k) + sum_k=0..N-1 sum_c 1/2 u_kc' R_kc
//   u_kc
// Decision vector u: for k = 0..N-1, for each contact c in stance at step k, u_kc = f (point)
// or [f; m] (surface), world frame. Net wrench of step k about the CoM:
//   w_k = [F_k; tau_k] = sum_c G_kc u_kc,  G_kc = [I 0; [r_kc]x I],  r_kc = p_kc - p_ref,k
// (p_ref,0 = x0's p, p_ref,k = x_ref's p of x_k).
// Structure exploited (srbd.hpp): the dynamics split into the rotation chain
// [Theta; omega] driven by tau (6 states, 3 inputs, time-varying) and three identical
// double-integrator chains [p_a; v_a] driven by F_a; with diagonal Q the cost splits the
// same way. Each chain is condensed by ltv_condensing.hpp (O(N^2)), giving the net-wrench
// Hessian Hw(j, l) = blockdiag(Dtr(j, l), Hrot(j, l)) with Dtr diagonal, and
//   H(jc, lc') = G_jc' Hw(j, l) G_lc' + delta R_jc
//              = [Dtr + S_j' Hrot S_l,  S_j' Hrot;  Hrot S_l,  Hrot]   (S = [r]x)
//   g(jc)      = G_jc' [gF(j); gtau(j)]
// so H costs O(N^2 nc^2) 3x3 products; no 12N x n prediction matrix is ever formed.
// Rows: every stance (k, c) contributes its cone (contact_cone.hpp) rotated by R_WC.
// Real-time: build() and unpack() do not allocate.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "rpc/mpc/block_row_qp.hpp"
#include "rpc/mpc/contact_cone.hpp"
#include "rpc/mpc/ltv_condensing.hpp"
#include "rpc/mpc/mpc_config.hpp"
#include "rpc/mpc/mpc_problem.hpp"

namespace rpc::mpc {

class CondensedMpcQp {
 public:
  explicit CondensedMpcQp(const MpcConfig& config);  // config validated by the caller

  /// Builds layout, H (lower triangle), g and the rows. False when the problem has
  /// non-finite entries or an inertia that is not positive definite (nothing usable then).
  bool build(const MpcProblem& problem);

  int num_variables() const { return n_; }
  int num_rows() const { return rows_.count; }
  /// n x n, lower triangle valid after build() (the solver factorises it in place).
  Eigen::Map<Eigen::MatrixXd> hessian() { return Eigen::Map<Eigen::MatrixXd>(H_.data(), n_, n_); }
  Eigen::Map<const Eigen::MatrixXd> hessian() const {
    return Eigen::Map<const Eigen::MatrixXd>(H_.data(), n_, n_);
  }
  Eigen::Map<const Eigen::VectorXd> gradient() const {
    return Eigen::Map<const Eigen::VectorXd>(g_.data(), n_);
  }
  /// J(u) = 1/2 u'Hu + g'u + constant().
  double constant() const;
  const QpRows& rows() const { return rows_; }
  /// First variable of u_kc, -1 when c is in swing at step k.
  int offset(int k, int c) const { return offset_[static_cast<std::size_t>(k * nc_ + c)]; }
  /// First row of (k, c) in rows(), -1 in swing.
  int first_row(int k, int c) const { return first_row_[static_cast<std::size_t>(k * nc_ + c)]; }
  const ContactSpec& contact(int c) const { return contacts_[static_cast<std::size_t>(c)]; }

  /// Wrench per (k, c) (column k nc + c, [f; m], zero in swing) and the states x_0..x_N
  /// predicted with u (column k). Precondition: build() on the same problem.
  void unpack(const Eigen::Ref<const Eigen::VectorXd>& u,
              Eigen::Matrix<double, 6, Eigen::Dynamic>& wrench,
              Eigen::Matrix<double, 12, Eigen::Dynamic>& states) const;

 private:
  bool inputs_finite(const MpcProblem& p) const;
  bool build_chains(const MpcProblem& p);
  void build_layout(const MpcProblem& p);
  void assemble_hessian(const MpcProblem& p);
  void assemble_gradient(const MpcProblem& p);
  void assemble_rows(const MpcProblem& p);

  int N_, nc_;
  double dt_, mass_;
  Eigen::Vector3d gravity_;
  std::vector<ContactSpec> contacts_;
  std::vector<ConeMatrix> cone_A_;
  std::vector<ConeVector> cone_b_;

  detail::LtvChain<6, 3> rot_;
  detail::LtvChain<2, 1> trans_[3];
  std::vector<Eigen::Matrix3d> I_inv_;  // k = 0..N
  std::vector<Eigen::Matrix3d> skew_;   // [r_kc]x
  Vector12d x0_ = Vector12d::Zero();
  double input_constant_ = 0.0;

  int n_ = 0;
  std::vector<int> offset_, first_row_;
  Eigen::VectorXd H_;  // n_max^2 storage, used as n x n column-major
  Eigen::VectorXd g_;
  QpRows rows_;
};

}  // namespace rpc::mpc
