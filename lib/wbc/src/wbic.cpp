#include "rpc/wbc/wbic.hpp"

#include <algorithm>

namespace rpc::wbc {

Wbic::TaskWorkspace::TaskWorkspace(int d, int nv)
    : Jpre(Eigen::MatrixXd::Zero(d, nv)),
      Jpre_pinv(Eigen::MatrixXd::Zero(nv, d)),
      L(Eigen::MatrixXd::Zero(d, d)),
      L_pinv(Eigen::MatrixXd::Zero(d, d)),
      MinvJT(Eigen::MatrixXd::Zero(nv, d)),
      Jbar(Eigen::MatrixXd::Zero(nv, d)),
      r(Eigen::VectorXd::Zero(d)),
      r2(Eigen::VectorXd::Zero(d)),
      s(Eigen::VectorXd::Zero(d)),
      pinv(d, 1e-9, kPinvAbsoluteTol) {}

Wbic::Wbic(const RobotSystem& robot, const TCIContainer& tci, const WbicConfig& config)
    : config_(config),
      act_(robot.model()),
      proj_(act_, tci.total_internal_dim()),
      cs_(tci, robot.nv()),
      nv_(robot.nv()),
      nf_(cs_.nf()),
      ni_(cs_.ni()),
      nc_(nf_ + ni_),
      na_(act_.num_actuated()),
      nfb_(act_.num_floating()),
      n_qp_(nfb_ + nf_),
      llt_(nv_),
      tree_inv_(robot.model().dof_parent()),
      pinv_c_(nc_, 1e-9, kPinvAbsoluteTol),
      qp_(n_qp_ > 0 ? n_qp_ : 1, n_qp_ > 0 ? nfb_ + nf_ : 0, n_qp_ > 0 ? cs_.num_cone_rows() : 0) {
  const auto Z = [](int r, int c) { return Eigen::MatrixXd::Zero(r, c); };
  Jc_ = Z(nc_, nv_);
  Lc_ = Z(nc_, nc_);
  Lc_pinv_ = Z(nc_, nc_);
  MinvJcT_ = Z(nv_, nc_);
  Jc_bar_ = Z(nv_, nc_);
  JJt_ = Z(nc_, nc_);
  JJt_pinv_ = Z(nc_, nc_);
  Jc_pinv_ = Z(nv_, nc_);
  N_kin_ = Z(nv_, nv_);
  N_dyn_ = Z(nv_, nv_);
  Jc_dot_v_ = Eigen::VectorXd::Zero(nc_);
  int max_d = 1;
  for (const auto& t : tci.tasks()) max_d = std::max(max_d, t->dim());
  Jc_ws_ = Z(max_d, nv_);
  Minv_ = Z(nv_, nv_);
  Linv_ = Z(nv_, nv_);
  stack_cols_.assign(nv_, 0);
  Jcs_ = Z(nc_, nv_);
  Pcs_ = Z(nv_, nc_);
  NPcs_ = Z(nv_, nv_);
  JbJcs_ = Z(nv_, nv_);
  Nr_ws_ = Z(nv_, nv_);
  cols_.assign(nv_, 0);
  row_col_.assign(max_d, -1);
  ws_.reserve(tci.tasks().size());
  for (const auto& t : tci.tasks()) ws_.emplace_back(t->dim(), nv_);
  G_ = Z(n_qp_, n_qp_);
  CE_ = Z(nfb_ + nf_, n_qp_);
  CI_ = Z(cs_.num_cone_rows(), n_qp_);
  g0_ = Eigen::VectorXd::Zero(n_qp_);
  ce0_ = Eigen::VectorXd::Zero(nfb_ + nf_);
  ci0_ = Eigen::VectorXd::Zero(cs_.num_cone_rows());
  warm_ = Eigen::VectorXi::Zero(cs_.num_cone_rows());
  for (Eigen::VectorXd* x : {&dq_, &qdot_cmd_, &qddot_cmd_, &qddot_, &tau_full_})
    *x = Eigen::VectorXd::Zero(nv_);
  F_ = Eigen::VectorXd::Zero(nf_);
  delta_f_ = Eigen::VectorXd::Zero(nfb_);
  lambda_ = Eigen::VectorXd::Zero(ni_);
  tau_a_ = Eigen::VectorXd::Zero(na_);
  cmd_.resize(na_);
}

void Wbic::constraint_projection(const RobotSystem& robot) {
  if (!tree_inv_.compute(robot.mass_matrix(), Minv_)) {
    llt_.compute(robot.mass_matrix());
    inverse_from_cholesky();
  }
  trace_Minv_ = Minv_.trace();
  Jc_.topRows(nf_) = cs_.Jc_active;
  Jc_.bottomRows(ni_) = cs_.J_int;
  Jc_dot_v_.head(nf_) = cs_.Jc_dot_v_active;
  Jc_dot_v_.tail(ni_) = cs_.J_int_dot_v;
  N_kin_.setIdentity();
  N_dyn_.setIdentity();
  dq_.setZero();
  qdot_cmd_.setZero();
  qddot_cmd_.setZero();
  if (nc_ == 0) return;
  // The stack's non-zero columns (feet: base and legs): every product with Jc
  // runs over those only (gathered into Jcs_, Jc = Jcs_ on those columns).
  int k = 0;
  for (int c = 0; c < nv_; ++c) {
    if (Jc_.col(c).cwiseAbs().maxCoeff() > 0.0) stack_cols_[k++] = c;
  }
  auto Jcs = Jcs_.leftCols(k);
  for (int a = 0; a < k; ++a) Jcs.col(a) = Jc_.col(stack_cols_[a]);
  // kinematic: Jc^+ = Jc^T (Jc Jc^T)^+,  N_kin = I - Jc^+ Jc
  JJt_.noalias() = Jcs * Jcs.transpose();
  pinv_c_.compute(JJt_, JJt_pinv_);
  auto P = Pcs_.topRows(k);  // rows of Jc^+ on the stack columns (Jc^+ is 0 elsewhere)
  P.noalias() = Jcs.transpose() * JJt_pinv_;
  auto NP = NPcs_.topLeftCorner(k, k);
  NP.noalias() = P * Jcs;
  for (int b = 0; b < k; ++b)
    for (int a = 0; a < k; ++a) N_kin_(stack_cols_[a], stack_cols_[b]) -= NP(a, b);
  // dynamic: Jbar_c = M^-1 Jc^T (Jc M^-1 Jc^T)^+,  N_dyn = I - Jbar_c Jc
  auto Minv_s = NPcs_.leftCols(k);  // M^-1 on the stack columns (NP is consumed above)
  for (int a = 0; a < k; ++a) Minv_s.col(a) = Minv_.col(stack_cols_[a]);
  MinvJcT_.noalias() = Minv_s * Jcs.transpose();
  Lc_.noalias() = Jc_ * MinvJcT_;
  pinv_c_.compute(Lc_, Lc_pinv_);
  Jc_bar_.noalias() = MinvJcT_ * Lc_pinv_;
  auto JbJ = JbJcs_.leftCols(k);
  JbJ.noalias() = Jc_bar_ * Jcs;
  for (int a = 0; a < k; ++a) N_dyn_.col(stack_cols_[a]) -= JbJ.col(a);
  qddot_cmd_.noalias() -= Jc_bar_ * Jc_dot_v_;  // qddot_cmd_ is zero here
}

void Wbic::inverse_from_cholesky() {
  // M = L L'  ->  M^-1 = L^-T L^-1: the triangular inverse (n^3/6 flops) and the
  // symmetric product (n^3/6), a third of solving M X = I (n^3).
  const Eigen::MatrixXd& L = llt_.matrixLLT();  // lower triangle holds L
  const int n = nv_;
  double* Li = Linv_.data();  // column-major, lower triangle used
  const double* Lp = L.data();
  for (int j = 0; j < n; ++j) {  // column j of L^-1: forward substitution, column axpys
    double* x = Li + static_cast<Eigen::Index>(n) * j;
    for (int i = j; i < n; ++i) x[i] = 0.0;
    x[j] = 1.0;
    for (int k = j; k < n; ++k) {
      const double* lk = Lp + static_cast<Eigen::Index>(n) * k;
      const double xk = x[k] / lk[k];
      x[k] = xk;
      for (int i = k + 1; i < n; ++i) x[i] -= xk * lk[i];
    }
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i <= j; ++i) {
      double acc = 0.0;  // sum_k Linv(k, i) Linv(k, j), k >= j
      for (int k = j; k < n; ++k) acc += Li[k + n * i] * Li[k + n * j];
      Minv_(i, j) = acc;
      Minv_(j, i) = acc;
    }
  }
}

bool Wbic::sparse_product(const Eigen::MatrixXd& J, const Eigen::MatrixXd& N,
                          Eigen::MatrixXd& out) {
  // out = J N over the non-zero columns of J only (task Jacobians are sparse: a
  // joint task has one entry per row, a foot task the base and one leg).
  const int d = static_cast<int>(J.rows());
  int k = 0;
  bool selection = true;  // at most one non-zero per row
  for (int i = 0; i < d; ++i) row_col_[i] = -1;
  for (int c = 0; c < nv_; ++c) {
    bool nz = false;
    for (int i = 0; i < d; ++i) {
      if (J(i, c) == 0.0) continue;
      nz = true;
      selection = selection && row_col_[i] == -1;
      row_col_[i] = c;
    }
    if (nz) cols_[k++] = c;
  }
  if (selection) {
    bool unit = true;  // rows of the identity: J = S, a joint selection
    for (int i = 0; i < d; ++i) {
      if (row_col_[i] < 0) {
        out.row(i).setZero();
        unit = false;
      } else {
        out.row(i) = J(i, row_col_[i]) * N.row(row_col_[i]);
        unit = unit && J(i, row_col_[i]) == 1.0;
      }
    }
    return unit;
  }
  if (2 * k > nv_) {
    if (d <= kFewRows) {  // a few rows: row-vector times matrix (GEMV), no GEMM packing of N
      for (int i = 0; i < d; ++i) out.row(i).noalias() = J.row(i) * N;
    } else {
      out.noalias() = J * N;
    }
    return false;
  }
  auto Jc = Jc_ws_.topLeftCorner(d, k);
  auto Nr = Nr_ws_.topRows(k);
  for (int a = 0; a < k; ++a) {
    Jc.col(a) = J.col(cols_[a]);
    Nr.row(a) = N.row(cols_[a]);
  }
  out.noalias() = Jc * Nr;
  return false;
}

void Wbic::task_step(const Task& t, TaskWorkspace& w, bool update_null_space) {
  // Two shortcuts, both exact:
  //  * a projected Jacobian with ||J_pre||_F^2 (times tr M^-1 at the dynamic level)
  //    <= absolute_tol has every eigenvalue of J_pre J_pre' (J_pre M^-1 J_pre')
  //    below the pseudo-inverse's absolute threshold, so its pseudo-inverse is 0
  //    and the task changes nothing (a stance foot's task in the contact null space);
  //  * the last task needs no null-space update, so J_pre^+ r is applied as
  //    J_pre' (L^+ r) without forming J_pre^+.
  const Eigen::MatrixXd& J = t.jacobian();
  const double tol = kPinvAbsoluteTol;
  //  * a joint selection J = S: N_kin is an orthogonal projector and N_dyn M^-1
  //    is symmetric with N_dyn idempotent, so J_pre J_pre' = S N_kin S' and
  //    J_pre M^-1 J_pre' = S N_dyn M^-1 S' are read off instead of multiplied.
  // Kinematic level: position and velocity commands.
  const bool unit = sparse_product(J, N_kin_, w.Jpre);
  const int d = t.dim();
  if (w.Jpre.squaredNorm() > tol) {
    if (unit) {
      for (int b = 0; b < d; ++b) {
        for (int a = 0; a < d; ++a) {
          w.L(a, b) = 0.5 * (N_kin_(row_col_[a], row_col_[b]) + N_kin_(row_col_[b], row_col_[a]));
        }
      }
    } else {
      w.L.noalias() = w.Jpre * w.Jpre.transpose();
    }
    if (update_null_space) {
      w.pinv.compute(w.L, w.L_pinv);
    } else {
      w.pinv.factor(w.L);
    }
    w.r = t.pos_err();
    w.r.noalias() -= J * dq_;
    w.r2 = t.desired_vel();
    w.r2.noalias() -= J * qdot_cmd_;
    if (update_null_space) {
      w.Jpre_pinv.noalias() = w.Jpre.transpose() * w.L_pinv;
      dq_.noalias() += w.Jpre_pinv * w.r;
      qdot_cmd_.noalias() += w.Jpre_pinv * w.r2;
      N_kin_.noalias() -= w.Jpre_pinv * w.Jpre;
    } else {
      w.pinv.apply(w.r, w.s);
      dq_.noalias() += w.Jpre.transpose() * w.s;
      w.pinv.apply(w.r2, w.s);
      qdot_cmd_.noalias() += w.Jpre.transpose() * w.s;
    }
  }
  // Acceleration level: dynamically consistent pseudo-inverse.
  sparse_product(J, N_dyn_, w.Jpre);
  if (w.Jpre.squaredNorm() * trace_Minv_ <= tol) return;
  if (d <= kFewRows) {  // a few columns: matrix-vector products, no GEMM packing of M^-1
    for (int i = 0; i < d; ++i) w.MinvJT.col(i).noalias() = Minv_ * w.Jpre.row(i).transpose();
  } else {
    w.MinvJT.noalias() = Minv_ * w.Jpre.transpose();
  }
  if (unit) {
    for (int b = 0; b < d; ++b) {
      for (int a = 0; a < d; ++a) {
        w.L(a, b) = 0.5 * (w.MinvJT(row_col_[a], b) + w.MinvJT(row_col_[b], a));
      }
    }
  } else {
    w.L.noalias() = w.Jpre * w.MinvJT;
  }
  if (update_null_space) {
    w.pinv.compute(w.L, w.L_pinv);
  } else {
    w.pinv.factor(w.L);
  }
  w.r = t.xddot_cmd() - t.jdot_v();
  w.r.noalias() -= J * qddot_cmd_;
  if (update_null_space) {
    w.Jbar.noalias() = w.MinvJT * w.L_pinv;
    qddot_cmd_.noalias() += w.Jbar * w.r;
    N_dyn_.noalias() -= w.Jbar * w.Jpre;
  } else {
    w.pinv.apply(w.r, w.s);
    qddot_cmd_.noalias() += w.MinvJT * w.s;
  }
}

void Wbic::prioritize(const TCIContainer& tci) {
  const auto& tasks = tci.tasks();
  int last = -1;  // the last enabled task needs no null-space update
  for (int i = 0; i < static_cast<int>(tasks.size()); ++i) {
    if (tasks[i]->enabled()) last = i;
  }
  for (int i = 0; i <= last; ++i) {
    if (tasks[i]->enabled()) task_step(*tasks[i], ws_[i], i < last);
  }
}

bool Wbic::solve_qp(const RobotSystem& robot) {
  if (n_qp_ == 0) {
    status_ = rpc::qp::QpStatus::Optimal;
    return true;
  }
  G_.setZero();
  G_.diagonal().head(nfb_).setConstant(config_.w_floating);
  G_.diagonal().tail(nf_).setConstant(config_.w_rf);
  g0_.head(nfb_).setZero();
  g0_.tail(nf_) = -config_.w_rf * cs_.F_des;
  CE_.setZero();
  if (nfb_ > 0) {
    CE_.topLeftCorner(nfb_, nfb_) = robot.mass_matrix().topLeftCorner(nfb_, nfb_);
    CE_.topRightCorner(nfb_, nf_) = -cs_.Jc.leftCols(nfb_).transpose();
    ce0_.head(nfb_) = robot.nonlinear_effects().head(nfb_);
    ce0_.head(nfb_).noalias() += robot.mass_matrix().topRows(nfb_) * qddot_cmd_;
  }
  for (int i = 0; i < nf_; ++i) CE_(nfb_ + i, nfb_ + i) = cs_.active(i) > 0.5 ? 0.0 : 1.0;
  ce0_.tail(nf_).setZero();
  CI_.rightCols(nf_) = cs_.U;
  ci0_ = -cs_.lower;
  status_ = qp_.set_hessian(G_);
  if (status_ != rpc::qp::QpStatus::Optimal) return false;
  const auto& res = qp_.solve(g0_, CE_, ce0_, CI_, ci0_, warm_);
  status_ = res.status;
  if (!res.optimal()) {
    warm_.setZero();
    return false;
  }
  warm_ = res.active_in;
  delta_f_ = res.x.head(nfb_);
  F_ = res.x.tail(nf_);
  return true;
}

bool Wbic::solve(const RobotSystem& robot, const TCIContainer& tci, const VecRef& q,
                 const VecRef& v) {
  (void)v;
  cs_.assemble(tci);
  constraint_projection(robot);
  prioritize(tci);
  if (!solve_qp(robot)) return false;
  finish(robot, q);
  return true;
}

void Wbic::finish(const RobotSystem& robot, const VecRef& q) {
  qddot_ = qddot_cmd_;
  qddot_.head(nfb_) += delta_f_;
  tau_full_ = robot.nonlinear_effects();
  tau_full_.noalias() += robot.mass_matrix() * qddot_;
  tau_full_.noalias() -= cs_.Jc.transpose() * F_;
  proj_.compute(cs_.J_int, tau_full_, lambda_, tau_a_);
  for (int k = 0; k < na_; ++k) {
    const int iv = act_.actuated_v()[k];
    cmd_.q_des(k) = q(act_.actuated_q()[k]) + dq_(iv);
    cmd_.qd_des(k) = qdot_cmd_(iv);
  }
  cmd_.tau_ff = tau_a_;
}

}  // namespace rpc::wbc
