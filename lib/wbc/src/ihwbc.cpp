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
/// A = (A + A') / 2 against the round-off of the products that built it.
void symmetrize(Eigen::Ref<Eigen::MatrixXd> A) {
  for (int i = 0; i < A.rows(); ++i) {
    for (int j = i + 1; j < A.cols(); ++j) A(j, i) = A(i, j) = 0.5 * (A(i, j) + A(j, i));
  }
}

/// set_hessian + solve warm-started from `warm` (updated; cleared on failure).
/// Returns the solution, or nullptr when the QP is not optimal.
const Eigen::VectorXd* solve_warm(rpc::qp::QpSolver& qp, const Eigen::MatrixXd& G,
                                  const Eigen::VectorXd& g0, const Eigen::MatrixXd& CE,
                                  const Eigen::VectorXd& ce0, const Eigen::MatrixXd& CI,
                                  const Eigen::VectorXd& ci0, Eigen::VectorXi& warm) {
  if (qp.set_hessian(G) != rpc::qp::QpStatus::Optimal) return nullptr;
  const auto& res = qp.solve(g0, CE, ce0, CI, ci0, warm);
  if (!res.optimal()) {
    warm.setZero();
    return nullptr;
  }
  warm = res.active_in;
  return &res.x;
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
      qp_(config.torque_limits ? n_ : 1, config.torque_limits ? m_eq_ : 0,
          config.torque_limits ? m_in_ : 0),
      qp_red_(std::max(nf_, 1), nf_, nf_ > 0 ? cs_.num_cone_rows() : 0),
      gram_(std::max(max_task_dim(tci), std::max(nf_, 1)), nv_),
      ne_(nfb_ + ni_),
      llt_H_(nv_),
      llt_S_(nfb_ + ni_),
      integ_(act_.num_actuated(), config.integrator, actuated_limits(act_, robot.model(), 0),
             actuated_limits(act_, robot.model(), 1), actuated_limits(act_, robot.model(), 2)) {
  const auto Z = [](int r, int c) { return Eigen::MatrixXd::Zero(r, c); };
  Eq_ = Z(ne_, nv_);
  EF_ = Z(ne_, nf_);
  Y_ = Z(nv_, ne_);
  S_ = Z(ne_, ne_);
  SinvEF_ = Z(ne_, nf_);
  Gred_ = Z(std::max(nf_, 1), std::max(nf_, 1));
  CEred_ = Z(nf_, std::max(nf_, 1));
  CIred_ = Z(nf_ > 0 ? cs_.num_cone_rows() : 0, std::max(nf_, 1));
  e_ = Eigen::VectorXd::Zero(ne_);
  u_ = Eigen::VectorXd::Zero(nv_);
  w0_ = Eigen::VectorXd::Zero(ne_);
  mu_ = Eigen::VectorXd::Zero(ne_);
  gred_ = Eigen::VectorXd::Zero(std::max(nf_, 1));
  ce0red_ = Eigen::VectorXd::Zero(nf_);
  ci0red_ = Eigen::VectorXd::Zero(CIred_.rows());
  warm_red_ = Eigen::VectorXi::Zero(CIred_.rows());
  ones_nf_ = Eigen::VectorXd::Ones(nf_);
  G_ = Eigen::MatrixXd::Zero(n_, n_);
  CE_ = Eigen::MatrixXd::Zero(m_eq_, n_);
  CI_ = Eigen::MatrixXd::Zero(m_in_, n_);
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
  G_.topLeftCorner(nv_, nv_).setZero();
  g0_.setZero();
  auto Gqq = G_.topLeftCorner(nv_, nv_);
  auto gq = g0_.head(nv_);
  for (const auto& t : tci.tasks()) {
    if (!t->enabled()) continue;
    const int d = t->dim();
    auto r = res_.head(d);
    r = t->jdot_v() - t->xddot_cmd();
    gram_.add(t->jacobian(), t->weight(), r, Gqq, gq);
  }
  if (nf_ > 0) {
    // Soft contact: w_contact ||Jc_active qddot + Jcdot_active v||^2 (inactive rows are 0).
    ones_nf_.setOnes();
    gram_.add(cs_.Jc_active, ones_nf_, cs_.Jc_dot_v_active, Gqq, gq, config_.w_contact);
  }
  Gqq.diagonal().array() += config_.lambda_qddot;
  symmetrize(Gqq);
  G_.bottomRightCorner(nf_, nf_).diagonal().setConstant(config_.lambda_rf);
  g0_.tail(nf_) = -config_.lambda_rf * cs_.F_des;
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
  const bool ok = config_.torque_limits ? solve_full(robot) : solve_condensed(robot);
  if (!ok) return false;
  finish(robot, q, v);
  return true;
}

bool Ihwbc::solve_full(const RobotSystem& robot) {
  build_equalities(robot);
  build_inequalities(robot);
  const Eigen::VectorXd* x = solve_warm(qp_, G_, g0_, CE_, ce0_, CI_, ci0_, warm_);
  if (x == nullptr) return false;
  qddot_ = x->head(nv_);
  F_ = x->tail(nf_);
  return true;
}

bool Ihwbc::solve_condensed(const RobotSystem& robot) {
  // H = Gqq (PD: lambda_qddot > 0), u = H^-1 g_q.
  llt_H_.compute(G_.topLeftCorner(nv_, nv_));
  if (llt_H_.info() != Eigen::Success) return false;
  u_ = g0_.head(nv_);
  llt_H_.solveInPlace(u_);
  if (ne_ > 0) {
    if (nfb_ > 0) {
      Eq_.topRows(nfb_) = robot.mass_matrix().topRows(nfb_);
      EF_.topRows(nfb_) = -cs_.Jc.leftCols(nfb_).transpose();
      e_.head(nfb_) = -robot.nonlinear_effects().head(nfb_);
    }
    if (ni_ > 0) {
      Eq_.bottomRows(ni_) = cs_.J_int;
      EF_.bottomRows(ni_).setZero();
      e_.tail(ni_) = -cs_.J_int_dot_v;
    }
    Y_ = Eq_.transpose();  // Y = H^-1 E_q^T
    llt_H_.solveInPlace(Y_);
    S_.noalias() = Eq_ * Y_;
    llt_S_.compute(S_);
    if (llt_S_.info() != Eigen::Success) return false;
    w0_ = e_;
    w0_.noalias() += Eq_ * u_;
  }
  if (nf_ > 0) {
    // Reduced QP over F: G = E_F' S^-1 E_F + lambda_rf I, g = g_F - E_F' S^-1 w0.
    Gred_.setZero();
    gred_ = g0_.tail(nf_);
    if (ne_ > 0) {
      SinvEF_ = EF_;
      llt_S_.solveInPlace(SinvEF_);
      Gred_.noalias() = EF_.transpose() * SinvEF_;
      gred_.noalias() -= SinvEF_.transpose() * w0_;
      symmetrize(Gred_);
    }
    Gred_.diagonal().array() += config_.lambda_rf;
    for (int i = 0; i < nf_; ++i) CEred_(i, i) = cs_.active(i) > 0.5 ? 0.0 : 1.0;
    CIred_ = cs_.U;
    ci0red_ = -cs_.lower;
    const Eigen::VectorXd* x =
        solve_warm(qp_red_, Gred_, gred_, CEred_, ce0red_, CIred_, ci0red_, warm_red_);
    if (x == nullptr) return false;
    F_ = x->head(nf_);
  }
  // qddot = -u - H^-1 E_q^T mu,  mu = -S^-1 (w0 - E_F F).
  qddot_ = -u_;
  if (ne_ > 0) {
    mu_ = w0_;
    if (nf_ > 0) mu_.noalias() -= EF_ * F_;
    llt_S_.solveInPlace(mu_);
    qddot_.noalias() += Y_ * mu_;  // -Y (-S^-1 (...))
  }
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
