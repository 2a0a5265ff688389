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
      pinv(d) {}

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
      pinv_c_(nc_),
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
  llt_.compute(robot.mass_matrix());  // M^-1 X is applied as solves, never formed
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
  // kinematic: Jc^+ = Jc^T (Jc Jc^T)^+
  JJt_.noalias() = Jc_ * Jc_.transpose();
  pinv_c_.compute(JJt_, JJt_pinv_);
  Jc_pinv_.noalias() = Jc_.transpose() * JJt_pinv_;
  N_kin_.noalias() -= Jc_pinv_ * Jc_;
  // dynamic: Jbar_c = M^-1 Jc^T (Jc M^-1 Jc^T)^+
  MinvJcT_ = Jc_.transpose();
  llt_.solveInPlace(MinvJcT_);
  Lc_.noalias() = Jc_ * MinvJcT_;
  pinv_c_.compute(Lc_, Lc_pinv_);
  Jc_bar_.noalias() = MinvJcT_ * Lc_pinv_;
  N_dyn_.noalias() -= Jc_bar_ * Jc_;
  qddot_cmd_.noalias() -= Jc_bar_ * Jc_dot_v_;  // qddot_cmd_ is zero here
}

void Wbic::sparse_product(const Eigen::MatrixXd& J, const Eigen::MatrixXd& N,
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
    for (int i = 0; i < d; ++i) {
      if (row_col_[i] < 0) {
        out.row(i).setZero();
      } else {
        out.row(i) = J(i, row_col_[i]) * N.row(row_col_[i]);
      }
    }
    return;
  }
  if (2 * k > nv_) {
    out.noalias() = J * N;
    return;
  }
  auto Jc = Jc_ws_.topLeftCorner(d, k);
  auto Nr = Nr_ws_.topRows(k);
  for (int a = 0; a < k; ++a) {
    Jc.col(a) = J.col(cols_[a]);
    Nr.row(a) = N.row(cols_[a]);
  }
  out.noalias() = Jc * Nr;
}

void Wbic::task_step(const Task& t, TaskWorkspace& w, bool update_null_space) {
  const Eigen::MatrixXd& J = t.jacobian();
  // Kinematic level: position and velocity commands.
  sparse_product(J, N_kin_, w.Jpre);
  w.L.noalias() = w.Jpre * w.Jpre.transpose();
  w.pinv.compute(w.L, w.L_pinv);
  w.Jpre_pinv.noalias() = w.Jpre.transpose() * w.L_pinv;
  w.r = t.pos_err();
  w.r.noalias() -= J * dq_;
  dq_.noalias() += w.Jpre_pinv * w.r;
  w.r = t.desired_vel();
  w.r.noalias() -= J * qdot_cmd_;
  qdot_cmd_.noalias() += w.Jpre_pinv * w.r;
  if (update_null_space) N_kin_.noalias() -= w.Jpre_pinv * w.Jpre;
  // Acceleration level: dynamically consistent pseudo-inverse.
  sparse_product(J, N_dyn_, w.Jpre);
  w.MinvJT = w.Jpre.transpose();
  llt_.solveInPlace(w.MinvJT);
  w.L.noalias() = w.Jpre * w.MinvJT;
  w.pinv.compute(w.L, w.L_pinv);
  w.Jbar.noalias() = w.MinvJT * w.L_pinv;
  w.r = t.xddot_cmd() - t.jdot_v();
  w.r.noalias() -= J * qddot_cmd_;
  qddot_cmd_.noalias() += w.Jbar * w.r;
  if (update_null_space) N_dyn_.noalias() -= w.Jbar * w.Jpre;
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
