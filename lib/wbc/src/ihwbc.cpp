#include "rpc/wbc/ihwbc.hpp"

#include <algorithm>

namespace rpc::wbc {

namespace {
int max_task_dim(const TCIContainer& tci) {
  int d = 1;
  for (const auto& t : tci.tasks()) d = std::max(d, t->dim());
  return d;
}
// Per actuated joint: 0 lower limit, 1 upper limit, 2 velocity limit (URDF).
Eigen::VectorXd actuated_limits(const Actuation& act, const rpc::model::Model& model, int which) {
  Eigen::VectorXd out(act.num_actuated());
  for (int k = 0; k < act.num_actuated(); ++k) {
    const auto& j = model.joints()[act.actuated_joints()[k]];
    out(k) = which == 0 ? j.lower : (which == 1 ? j.upper : j.velocity_limit);
  }
  return out;
}
}  // namespace

Ihwbc::Ihwbc(const RobotSystem& robot, const TCIContainer& tci, const IhwbcConfig& config)
    : config_(config),
      act_(robot.model()),
      proj_(act_, tci.total_internal_dim()),
      cs_(tci, robot.nv()),
      nv_(robot.nv()),
      nf_(cs_.nf()),
      ni_(cs_.ni()),
      na_(act_.num_actuated()),
      nfb_(act_.num_floating()),
      n_(nv_ + nf_),
      m_eq_(nfb_ + ni_ + nf_),
      m_in_(cs_.num_cone_rows() + (config.torque_limits ? 2 * act_.num_actuated() : 0)),
      qp_(n_, m_eq_, m_in_),
      integ_(act_.num_actuated(), config.integrator, actuated_limits(act_, robot.model(), 0),
             actuated_limits(act_, robot.model(), 1), actuated_limits(act_, robot.model(), 2)) {
  G_ = Eigen::MatrixXd::Zero(n_, n_);
  CE_ = Eigen::MatrixXd::Zero(m_eq_, n_);
  CI_ = Eigen::MatrixXd::Zero(m_in_, n_);
  WJ_ = Eigen::MatrixXd::Zero(max_task_dim(tci), nv_);
  T_ = Eigen::MatrixXd::Zero(na_, nv_);
  TA_ = Eigen::MatrixXd::Zero(na_, n_);
  g0_ = Eigen::VectorXd::Zero(n_);
  ce0_ = Eigen::VectorXd::Zero(m_eq_);
  ci0_ = Eigen::VectorXd::Zero(m_in_);
  res_ = Eigen::VectorXd::Zero(max_task_dim(tci));
  tau_lim_ = Eigen::Map<const Eigen::VectorXd>(act_.effort_limits().data(), na_);
  Tb_ = Eigen::VectorXd::Zero(na_);
  warm_ = Eigen::VectorXi::Zero(m_in_);
  qddot_ = Eigen::VectorXd::Zero(nv_);
  F_ = Eigen::VectorXd::Zero(nf_);
  lambda_ = Eigen::VectorXd::Zero(ni_);
  tau_full_ = Eigen::VectorXd::Zero(nv_);
  tau_a_ = Eigen::VectorXd::Zero(na_);
  qa_ = Eigen::VectorXd::Zero(na_);
  va_ = Eigen::VectorXd::Zero(na_);
  qdda_ = Eigen::VectorXd::Zero(na_);
  cmd_.resize(na_);
}

void Ihwbc::build_cost(const TCIContainer& tci) {
  G_.setZero();
  g0_.setZero();
  auto Gqq = G_.topLeftCorner(nv_, nv_);
  auto gq = g0_.head(nv_);
  for (const auto& t : tci.tasks()) {
    if (!t->enabled()) continue;
    const int d = t->dim();
    auto WJ = WJ_.topRows(d);
    auto r = res_.head(d);
    WJ.noalias() = t->weight().asDiagonal() * t->jacobian();
    r = t->jdot_v() - t->xddot_cmd();
    Gqq.noalias() += t->jacobian().transpose() * WJ;
    gq.noalias() += WJ.transpose() * r;
  }
  if (nf_ > 0) {
    Gqq.noalias() += config_.w_contact * (cs_.Jc_active.transpose() * cs_.Jc_active);
    gq.noalias() += config_.w_contact * (cs_.Jc_active.transpose() * cs_.Jc_dot_v_active);
  }
  Gqq.diagonal().array() += config_.lambda_qddot;
  G_.bottomRightCorner(nf_, nf_).diagonal().setConstant(config_.lambda_rf);
  g0_.tail(nf_) = -config_.lambda_rf * cs_.F_des;
  // Symmetrize against round-off of the products above.
  for (int i = 0; i < n_; ++i) {
    for (int j = i + 1; j < n_; ++j) G_(j, i) = G_(i, j) = 0.5 * (G_(i, j) + G_(j, i));
  }
}

void Ihwbc::build_equalities(const RobotSystem& robot) {
  CE_.setZero();
  if (nfb_ > 0) {
    CE_.topLeftCorner(nfb_, nv_) = robot.mass_matrix().topRows(nfb_);
    CE_.block(0, nv_, nfb_, nf_) = -cs_.Jc.leftCols(nfb_).transpose();
    ce0_.head(nfb_) = robot.nonlinear_effects().head(nfb_);
  }
  if (ni_ > 0) {
    CE_.block(nfb_, 0, ni_, nv_) = cs_.J_int;
    ce0_.segment(nfb_, ni_) = cs_.J_int_dot_v;
  }
  const int r0 = nfb_ + ni_;
  for (int i = 0; i < nf_; ++i) CE_(r0 + i, nv_ + i) = cs_.active(i) > 0.5 ? 0.0 : 1.0;
  ce0_.tail(nf_).setZero();
}

void Ihwbc::build_inequalities(const RobotSystem& robot) {
  const int nr = cs_.num_cone_rows();
  CI_.topRightCorner(nr, nf_) = cs_.U;
  ci0_.head(nr) = -cs_.lower;
  if (!config_.torque_limits) return;
  // tau_a = T (M qddot - Jc^T F + nle) = TA x + Tb
  proj_.torque_map(cs_.J_int, T_);
  TA_.leftCols(nv_).noalias() = T_ * robot.mass_matrix();
  TA_.rightCols(nf_).noalias() = -T_ * cs_.Jc.transpose();
  Tb_.noalias() = T_ * robot.nonlinear_effects();
  CI_.block(nr, 0, na_, n_) = -TA_;
  ci0_.segment(nr, na_) = tau_lim_ - Tb_;
  CI_.block(nr + na_, 0, na_, n_) = TA_;
  ci0_.segment(nr + na_, na_) = tau_lim_ + Tb_;
}

bool Ihwbc::solve(const RobotSystem& robot, const TCIContainer& tci, const VecRef& q,
                  const VecRef& v) {
  cs_.assemble(tci);
  build_cost(tci);
  build_equalities(robot);
  build_inequalities(robot);
  if (qp_.set_hessian(G_) != rpc::qp::QpStatus::Optimal) return false;
  const auto& res = qp_.solve(g0_, CE_, ce0_, CI_, ci0_, warm_);
  if (!res.optimal()) {
    warm_.setZero();
    return false;
  }
  warm_ = res.active_in;
  qddot_ = res.x.head(nv_);
  F_ = res.x.tail(nf_);
  finish(robot, q, v);
  return true;
}

void Ihwbc::finish(const RobotSystem& robot, const VecRef& q, const VecRef& v) {
  tau_full_ = robot.nonlinear_effects();
  tau_full_.noalias() += robot.mass_matrix() * qddot_;
  tau_full_.noalias() -= cs_.Jc.transpose() * F_;
  proj_.compute(cs_.J_int, tau_full_, lambda_, tau_a_);
  for (int k = 0; k < na_; ++k) {
    qa_(k) = q(act_.actuated_q()[k]);
    va_(k) = v(act_.actuated_v()[k]);
    qdda_(k) = qddot_(act_.actuated_v()[k]);
  }
  integ_.integrate(qdda_, qa_, va_);
  cmd_.q_des = integ_.q_cmd();
  cmd_.qd_des = integ_.qd_cmd();
  cmd_.tau_ff = tau_a_;
}

}  // namespace rpc::wbc
