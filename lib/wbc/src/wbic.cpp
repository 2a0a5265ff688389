#include "rpc/wbc/wbic.hpp"

#include <algorithm>

namespace rpc::wbc {

Wbic::TaskWorkspace::TaskWorkspace(int d, int nv)
    : JpreT(Eigen::MatrixXd::Zero(nv, d)),
      V(Eigen::MatrixXd::Zero(nv, d)),
      L(Eigen::MatrixXd::Zero(d, d)),
      F(Eigen::MatrixXd::Zero(d, d)),
      MinvJT(Eigen::MatrixXd::Zero(nv, d)),
      W(Eigen::MatrixXd::Zero(nv, d)),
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
  Fc_ = Z(nc_, nc_);
  MinvJcT_ = Z(nv_, nc_);
  Wc_ = Z(nv_, nc_);
  JJt_ = Z(nc_, nc_);
  N_kin_ = Z(nv_, nv_);
  P_dyn_ = Z(nv_, nv_);
  Jc_dot_v_ = Eigen::VectorXd::Zero(nc_);
  Jc_dot_v_ws_ = Eigen::VectorXd::Zero(nc_);
  int max_d = 1;
  for (const auto& t : tci.tasks()) max_d = std::max(max_d, t->dim());
  Minv_ = Z(nv_, nv_);
  Linv_ = Z(nv_, nv_);
  stack_cols_.assign(nv_, 0);
  Jcs_ = Z(nc_, nv_);
  Pcs_ = Z(nv_, nc_);
  NPcs_ = Z(nv_, nv_);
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

namespace {

/// N -= V V' (V: first r columns), N symmetric: the lower triangle, column j getting
/// -sum_a V(j, a) V(j:, a) in groups of up to four columns of V (one vectorised pass per
/// group), then mirrored, so N stays exactly symmetric. (The full update without mirror,
/// or a GEMM, measured 0.4-1 % more instructions per WBIC tick.)
void symmetric_downdate(Eigen::MatrixXd& N, const Eigen::MatrixXd& V, int r) {
  using Seg = Eigen::Map<Eigen::VectorXd>;
  using CSeg = Eigen::Map<const Eigen::VectorXd>;
  const int n = static_cast<int>(N.rows());
  const std::ptrdiff_t ldv = V.rows();
  double* nd = N.data();
  const double* vd = V.data();
  for (int j = 0; j < n; ++j) {
    const int i0 = j, m = n - j;
    Seg col(nd + static_cast<std::ptrdiff_t>(n) * j + i0, m);
    for (int a = 0; a < r; a += 4) {
      const double* v0 = vd + ldv * a + i0;
      switch (std::min(4, r - a)) {
        case 1:
          col.noalias() -= v0[j - i0] * CSeg(v0, m);
          break;
        case 2:
          col.noalias() -= v0[j - i0] * CSeg(v0, m) + v0[ldv + j - i0] * CSeg(v0 + ldv, m);
          break;
        case 3:
          col.noalias() -= v0[j - i0] * CSeg(v0, m) + v0[ldv + j - i0] * CSeg(v0 + ldv, m) +
                           v0[2 * ldv + j - i0] * CSeg(v0 + 2 * ldv, m);
          break;
        default:
          col.noalias() -= v0[j - i0] * CSeg(v0, m) + v0[ldv + j - i0] * CSeg(v0 + ldv, m) +
                           v0[2 * ldv + j - i0] * CSeg(v0 + 2 * ldv, m) +
                           v0[3 * ldv + j - i0] * CSeg(v0 + 3 * ldv, m);
          break;
      }
    }
  }
  for (int j = 0; j < n; ++j) {
    for (int i = j + 1; i < n; ++i) nd[j + static_cast<std::ptrdiff_t>(n) * i] = nd[i + static_cast<std::ptrdiff_t>(n) * j];
  }
}

}  // namespace

void Wbic::constraint_projection(const RobotSystem& robot) {
  if (!tree_inv_.compute(robot.mass_matrix(), Minv_)) {
    llt_.compute(robot.mass_matrix());
    inverse_from_cholesky();
  }
  Jc_.topRows(nf_) = cs_.Jc_active;
  Jc_.bottomRows(ni_) = cs_.J_int;
  Jc_dot_v_.head(nf_) = cs_.Jc_dot_v_active;
  Jc_dot_v_.tail(ni_) = cs_.J_int_dot_v;
  N_kin_.setIdentity();
  P_dyn_ = Minv_;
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
  // kinematic: Jc^+ = Jc^T (Jc Jc^T)^+,  N_kin = I - Jc^+ Jc (symmetrised: an orthogonal projector)
  // With (Jc Jc^T)^+ = F F' (PseudoInverse::compute_factor): Jc^+ Jc = V V', V = Jc^T F,
  // non-zero on the stack columns only.
  JJt_.noalias() = Jcs * Jcs.transpose();
  int r = pinv_c_.compute_factor(JJt_, Fc_);
  auto V = Pcs_.topLeftCorner(k, r);
  V.noalias() = Jcs.transpose() * Fc_.leftCols(r);
  auto NP = NPcs_.topLeftCorner(k, k);
  NP.noalias() = V * V.transpose();
  for (int b = 0; b < k; ++b) {
    for (int a = 0; a < k; ++a) {
      N_kin_(stack_cols_[a], stack_cols_[b]) -= 0.5 * (NP(a, b) + NP(b, a));
    }
  }
  // dynamic: Jbar_c = M^-1 Jc^T (Jc M^-1 Jc^T)^+,  N_dyn = I - Jbar_c Jc, kept as
  // P_dyn = N_dyn M^-1 = M^-1 - W W' with (Jc M^-1 Jc^T)^+ = F F', W = M^-1 Jc^T F
  // (symmetric), and qddot_0 = -Jbar_c Jcdot v = -W (F' Jcdot v).
  auto Minv_s = NPcs_.leftCols(k);  // M^-1 on the stack columns (NP is consumed above)
  for (int a = 0; a < k; ++a) Minv_s.col(a) = Minv_.col(stack_cols_[a]);
  MinvJcT_.noalias() = Minv_s * Jcs.transpose();
  Lc_.noalias() = Jc_ * MinvJcT_;
  r = pinv_c_.compute_factor(Lc_, Fc_);
  auto W = Wc_.leftCols(r);
  W.noalias() = MinvJcT_ * Fc_.leftCols(r);
  symmetric_downdate(P_dyn_, Wc_, r);
  auto t = Jc_dot_v_ws_.head(r);
  t.noalias() = Fc_.leftCols(r).transpose() * Jc_dot_v_;
  qddot_cmd_.noalias() -= W * t;  // qddot_cmd_ is zero here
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

bool Wbic::scan_columns(const Eigen::MatrixXd& J) {
  // The non-zero columns of J (cols_[0..k_)); a selection has at most one non-zero per row
  // (row_col_[i], -1 for an empty row).
  const int d = static_cast<int>(J.rows());
  int k = 0;
  bool selection = true;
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
  k_ = k;
  return selection;
}

double Wbic::project(const Eigen::MatrixXd& J, const Eigen::MatrixXd& S, bool selection,
                     Eigen::MatrixXd& out, Eigen::MatrixXd& L, bool form_out) const {
  // out = S J' (nv x d) and L = J S J' (d x d, lower triangle), S symmetric, summed over
  // the non-zero columns of J; a selection reads L off S (and, with form_out false, leaves
  // out alone: the caller uses S's columns). Returns ||S J'||_F^2.
  const int d = static_cast<int>(J.rows());
  double sq = 0.0;
  if (selection) {
    for (int i = 0; i < d; ++i) {
      const int c = row_col_[i];
      if (c < 0) {
        if (form_out) out.col(i).setZero();
      } else if (form_out) {
        out.col(i) = J(i, c) * S.col(c);
        sq += out.col(i).squaredNorm();
      } else {
        sq += J(i, c) * J(i, c) * S.col(c).squaredNorm();
      }
    }
    for (int b = 0; b < d; ++b) {
      for (int a = b; a < d; ++a) {
        const int ca = row_col_[a], cb = row_col_[b];
        L(a, b) = ca < 0 || cb < 0 ? 0.0 : J(a, ca) * J(b, cb) * S(ca, cb);
      }
    }
    return sq;
  }
  const int k = k_;
  if (2 * k > nv_) {  // dense rows: matrix-vector products
    for (int i = 0; i < d; ++i) out.col(i).noalias() = S * J.row(i).transpose();
  } else {
    for (int i = 0; i < d; ++i) {
      auto o = out.col(i);
      o = J(i, cols_[0]) * S.col(cols_[0]);
      for (int a = 1; a < k; ++a) o.noalias() += J(i, cols_[a]) * S.col(cols_[a]);
    }
  }
  for (int b = 0; b < d; ++b) {
    for (int a = b; a < d; ++a) {
      double acc = 0.0;
      for (int c = 0; c < k; ++c) acc += J(a, cols_[c]) * out(cols_[c], b);
      L(a, b) = acc;
    }
  }
  return out.squaredNorm();
}

void Wbic::add_selected(const Eigen::MatrixXd& J, const Eigen::MatrixXd& S,
                        const Eigen::VectorXd& s, Eigen::VectorXd& x) const {
  // x += S J' s for a selection J (row i: J(i, row_col_[i]) e'), straight from S's columns.
  for (int i = 0; i < static_cast<int>(J.rows()); ++i) {
    const int c = row_col_[i];
    if (c >= 0) x.noalias() += (J(i, c) * s(i)) * S.col(c);
  }
}

void Wbic::task_step(const Task& t, TaskWorkspace& w, bool update_null_space) {
  // Both projectors are kept symmetric: N_kin (an orthogonal projector, N' = N = N N) and
  // P_dyn = N_dyn M^-1 (N_dyn M^-1 = M^-1 N_dyn' and N_dyn N_dyn = N_dyn). Hence
  //   kinematic: J_pre' = N_kin J',  J_pre J_pre' = J N_kin J',  N_kin -= J_pre^+ J_pre
  //              = J_pre' L^+ J_pre (symmetric);
  //   dynamic:   M^-1 J_pre' = P_dyn J',  J_pre M^-1 J_pre' = J P_dyn J',
  //              Jbar_pre = P_dyn J' L^+,  P_dyn -= Jbar_pre J_pre M^-1 = Jbar_pre (P_dyn J')'.
  // Products run over J's non-zero columns; a joint selection reads L off the projector.
  // Shortcuts: a task whose pseudo-inverse is 0 changes nothing and is skipped
  // (kinematic: ||J_pre||_F^2 <= absolute_tol, then at both levels, see below; dynamic:
  // max diag(L) <= absolute_tol, the pseudo-inverse's own rank-0 condition), e.g. a stance
  // foot in the contact null space; the last task applies its pseudo-inverses to vectors
  // (no null-space update).
  const Eigen::MatrixXd& J = t.jacobian();
  const double tol = kPinvAbsoluteTol;
  const bool selection = scan_columns(J);
  if (k_ == 0) return;  // J = 0: nothing to do at either level
  // Kinematic level: position and velocity commands.
  // The last task with a selection J (a joint task) uses the projectors' columns directly.
  const bool form = update_null_space || !selection;
  const double sq = project(J, N_kin_, selection, w.JpreT, w.L, form);
  const bool in_span = !(sq > tol);
  if (!in_span) {
    int rank = 0;
    if (update_null_space) {
      rank = w.pinv.compute_factor(w.L, w.F);
    } else {
      w.pinv.factor(w.L);
    }
    w.r = t.pos_err();
    w.r.noalias() -= J * dq_;
    w.r2 = t.desired_vel();
    w.r2.noalias() -= J * qdot_cmd_;
    if (update_null_space) {  // J_pre^+ = J_pre' F F' = V F', N_kin -= V V'
      if (rank > 0) {
        const auto F = w.F.leftCols(rank);
        auto V = w.V.leftCols(rank);
        V.noalias() = w.JpreT.lazyProduct(F);
        auto s = w.s.head(rank);
        s.noalias() = F.transpose() * w.r;
        dq_.noalias() += V * s;
        s.noalias() = F.transpose() * w.r2;
        qdot_cmd_.noalias() += V * s;
        symmetric_downdate(N_kin_, w.V, rank);
      }
    } else {
      w.pinv.apply(w.r, w.s);
      if (form) {
        dq_.noalias() += w.JpreT * w.s;
      } else {
        add_selected(J, N_kin_, w.s, dq_);
      }
      w.pinv.apply(w.r2, w.s);
      if (form) {
        qdot_cmd_.noalias() += w.JpreT * w.s;
      } else {
        add_selected(J, N_kin_, w.s, qdot_cmd_);
      }
    }
  }
  // Acceleration level: dynamically consistent pseudo-inverse.
  // J N_kin = 0 <=> J in the row space of the stack above <=> J N_dyn = 0 (N_kin and N_dyn
  // have the same range, the stack's null space): such a task (a stance foot) is skipped
  // here too. Its J P_dyn J' is only rounding noise (~1e-12 on the humanoid, below the
  // 1e-10 threshold, but P_dyn = M^-1 - ... carries the scale of M^-1), whereas the
  // kinematic test sees ||J N_kin||^2 ~ 1e-28.
  if (in_span) return;
  project(J, P_dyn_, selection, w.MinvJT, w.L, form);
  if (w.L.diagonal().maxCoeff() <= tol) return;
  int rank = 0;
  if (update_null_space) {
    rank = w.pinv.compute_factor(w.L, w.F);
  } else {
    w.pinv.factor(w.L);
  }
  w.r = t.xddot_cmd() - t.jdot_v();
  w.r.noalias() -= J * qddot_cmd_;
  if (update_null_space) {  // Jbar_pre = (P_dyn J') F F' = W F', P_dyn -= W W'
    if (rank > 0) {
      const auto F = w.F.leftCols(rank);
      auto W = w.W.leftCols(rank);
      W.noalias() = w.MinvJT.lazyProduct(F);
      auto s = w.s.head(rank);
      s.noalias() = F.transpose() * w.r;
      qddot_cmd_.noalias() += W * s;
      symmetric_downdate(P_dyn_, w.W, rank);
    }
  } else {
    w.pinv.apply(w.r, w.s);
    if (form) {
      qddot_cmd_.noalias() += w.MinvJT * w.s;
    } else {
      add_selected(J, P_dyn_, w.s, qddot_cmd_);
    }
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
  // G depends on the weights only: factorised once and reused while they are unchanged
  // (QpSolver::solve starts every solve from the stored L^-T).
  if (!qp_.has_hessian() || hessian_w_[0] != config_.w_floating || hessian_w_[1] != config_.w_rf) {
    G_.setZero();
    G_.diagonal().head(nfb_).setConstant(config_.w_floating);
    G_.diagonal().tail(nf_).setConstant(config_.w_rf);
    status_ = qp_.set_hessian(G_);
    if (status_ != rpc::qp::QpStatus::Optimal) return false;
    hessian_w_[0] = config_.w_floating;
    hessian_w_[1] = config_.w_rf;
  }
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
