#include "rpc/qp/qp_solver.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace rpc::qp {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

QpSolver::QpSolver(int n, int m_eq, int m_in, const QpOptions& options) : options_(options) {
  resize(n, m_eq, m_in);
}

void QpSolver::resize(int n, int m_eq, int m_in) {
  if (n < 1 || m_eq < 0 || m_in < 0) {
    throw std::invalid_argument("QpSolver: need n >= 1, m_eq >= 0, m_in >= 0");
  }
  n_ = n;
  m_eq_ = m_eq;
  m_in_ = m_in;
  hessian_ok_ = false;
  G_.setZero(n, n);
  llt_ = Eigen::LLT<Eigen::MatrixXd>(n);
  J0_.setZero(n, n);
  J_.setZero(n, n);
  R_.setZero(n, n);
  d_.setZero(n);
  z_.setZero(n);
  r_.setZero(n);
  w_.setZero(n);
  hh_.setZero(n);
  x_.setZero(n);
  u_.setZero(n);
  s_.setZero(m_in);
  ci_norm_.setZero(m_in);
  ce_norm_.setZero(m_eq);
  active_.setZero(n);
  is_active_in_.setZero(m_in);
  eq_skipped_.setZero(m_eq);
  guess_.setZero(m_in);
  result_.x.setZero(n);
  result_.lambda_eq.setZero(m_eq);
  result_.lambda_in.setZero(m_in);
  result_.active.setZero(n);
  result_.active_in.setZero(m_in);
  result_.num_active = 0;
}

QpStatus QpSolver::set_hessian(const MatRef& G) {
  hessian_ok_ = false;
  if (G.rows() != n_ || G.cols() != n_ || !G.allFinite()) return QpStatus::InvalidInput;
  const double scale = std::max(1.0, G.cwiseAbs().maxCoeff());
  for (int j = 0; j < n_; ++j) {
    for (int i = j + 1; i < n_; ++i) {
      if (std::abs(G(i, j) - G(j, i)) > options_.symmetry_tol * scale) {
        return QpStatus::InvalidInput;
      }
    }
  }
  G_ = G;
  llt_.compute(G_);
  if (llt_.info() != Eigen::Success) return QpStatus::NotPositiveDefinite;
  // Guard against a numerically singular factor (LLT only rejects non-positive pivots).
  const auto& L = llt_.matrixLLT();
  const double dmax = L.diagonal().maxCoeff();
  if (!(L.diagonal().minCoeff() > 1e-12 * dmax)) return QpStatus::NotPositiveDefinite;
  J0_.setIdentity();
  llt_.matrixU().solveInPlace(J0_);  // L' J0 = I  ->  J0 = L^{-T}
  hessian_ok_ = true;
  return QpStatus::Optimal;
}

const QpResult& QpSolver::solve(const MatRef& G, const VecRef& g0, const MatRef& CE,
                                const VecRef& ce0, const MatRef& CI, const VecRef& ci0) {
  const QpStatus hs = set_hessian(G);
  if (hs != QpStatus::Optimal) {
    result_.status = hs;
    result_.message = hs == QpStatus::NotPositiveDefinite
                          ? "G is not positive definite (Cholesky failed)"
                          : "G has wrong size, non-finite entries or is not symmetric";
    result_.iterations = 0;
    result_.active_set_changes = 0;
    result_.num_active = 0;
    result_.blocking_index = -1;
    return result_;
  }
  return solve_impl(g0, CE, ce0, CI, ci0, nullptr);
}

const QpResult& QpSolver::solve(const VecRef& g0, const MatRef& CE, const VecRef& ce0,
                                const MatRef& CI, const VecRef& ci0) {
  return solve_impl(g0, CE, ce0, CI, ci0, nullptr);
}

const QpResult& QpSolver::solve(const VecRef& g0, const MatRef& CE, const VecRef& ce0,
                                const MatRef& CI, const VecRef& ci0,
                                const IntVecRef& warm_active_in) {
  if (warm_active_in.size() != m_in_) {
    result_.status = QpStatus::InvalidInput;
    result_.message = "warm_active_in has wrong size";
    return result_;
  }
  return solve_impl(g0, CE, ce0, CI, ci0, warm_active_in.data());
}

bool QpSolver::check_inputs(const VecRef& g0, const MatRef& CE, const VecRef& ce0, const MatRef& CI,
                            const VecRef& ci0) const {
  if (g0.size() != n_ || ce0.size() != m_eq_ || ci0.size() != m_in_) return false;
  if (CE.rows() != m_eq_ || (m_eq_ > 0 && CE.cols() != n_)) return false;
  if (CI.rows() != m_in_ || (m_in_ > 0 && CI.cols() != n_)) return false;
  return g0.allFinite() && ce0.allFinite() && ci0.allFinite() && CE.allFinite() && CI.allFinite();
}

const QpResult& QpSolver::solve_impl(const VecRef& g0, const MatRef& CE, const VecRef& ce0,
                                     const MatRef& CI, const VecRef& ci0, const int* warm) {
  steps_ = 0;
  changes_ = 0;
  passes_ = 0;
  blocking_ = -1;
  blocking_eq_ = false;
  q_ = 0;
  num_eq_active_ = 0;
  is_active_in_.setZero();
  if (!hessian_ok_) return finish(QpStatus::InvalidInput, "no valid Hessian set", g0);
  if (!check_inputs(g0, CE, ce0, CI, ci0)) {
    return finish(QpStatus::InvalidInput, "wrong size or non-finite entry in g0/CE/ce0/CI/ci0", g0);
  }
  max_steps_ =
      options_.max_iterations > 0 ? options_.max_iterations : 3 * (n_ + m_eq_ + m_in_) + 10;
  if (m_in_ > 0) ci_norm_ = CI.rowwise().norm();
  if (m_eq_ > 0) ce_norm_ = CE.rowwise().norm();
  J_ = J0_;
  add_equalities(CE);
  if (warm != nullptr && m_in_ > 0) {
    apply_warm_start(CI, warm, g0, ce0, ci0);
  } else {
    recompute_primal_dual(g0, ce0, ci0);
  }
  // Dependent equalities were skipped: they must hold at the equality-constrained point.
  for (int i = 0; i < m_eq_; ++i) {
    if (eq_skipped_(i) == 0) continue;
    const double res = CE.row(i).dot(x_) + ce0(i);
    if (std::abs(res) > options_.feasibility_tol * row_scale(ce_norm_(i))) {
      blocking_ = i;
      blocking_eq_ = true;
      return finish(QpStatus::Infeasible,
                    "equality constraints are linearly dependent and inconsistent", g0);
    }
  }
  const QpStatus st = dual_loop(CI, ci0);
  const char* msg = "optimal";
  if (st == QpStatus::Infeasible) {
    msg = "inequality constraint cannot be satisfied together with the active set";
  } else if (st == QpStatus::MaxIterations) {
    msg = "iteration limit reached";
  }
  return finish(st, msg, g0);
}

void QpSolver::add_equalities(const MatRef& CE) {
  eq_skipped_.setZero();
  for (int i = 0; i < m_eq_; ++i) {
    if (ce_norm_(i) == 0.0) {  // a zero row: dependent on anything (consistency checked later)
      eq_skipped_(i) = 1;
      continue;
    }
    compute_step(CE.row(i).transpose());
    if (step_is_dependent()) {
      eq_skipped_(i) = 1;  // consistency checked once x is known
      continue;
    }
    add_constraint(-(i + 1), 0.0);
    ++num_eq_active_;
  }
}

void QpSolver::apply_warm_start(const MatRef& CI, const int* warm, const VecRef& g0,
                                const VecRef& ce0, const VecRef& ci0) {
  for (int j = 0; j < m_in_; ++j) {
    if (warm[j] == 0 || q_ >= n_) continue;
    compute_step(CI.row(j).transpose());
    if (step_is_dependent()) continue;  // left to the dual loop
    add_constraint(j, 0.0);
  }
  recompute_primal_dual(g0, ce0, ci0);
  // Drop guessed constraints with negative multipliers, most negative first, until the
  // pair (x, A) is dual feasible.
  while (q_ > num_eq_active_) {
    int worst = -1;
    double most = 0.0;
    for (int k = num_eq_active_; k < q_; ++k) {
      if (u_(k) < most) {
        most = u_(k);
        worst = k;
      }
    }
    if (worst < 0) break;
    drop_constraint(worst);
    recompute_primal_dual(g0, ce0, ci0);
  }
}

// For the active set A (normals N, offsets b, N'x + b = 0), in the variables x = J y with
// J'GJ = I and J'N = [R; 0]:  y1 = -R^{-T} b,  y2 = -J2' g0,  u = R^{-1} (y1 + J1' g0).
void QpSolver::recompute_primal_dual(const VecRef& g0, const VecRef& ce0, const VecRef& ci0) {
  const int q = q_;
  d_.noalias() = J_.transpose() * g0;
  for (int k = 0; k < q; ++k) {
    const int code = active_(k);
    w_(k) = code < 0 ? -ce0(-code - 1) : -ci0(code);
  }
  if (q > 0) {
    auto y1 = w_.head(q);
    R_.topLeftCorner(q, q).triangularView<Eigen::Upper>().transpose().solveInPlace(y1);
  }
  x_.noalias() = -J_.rightCols(n_ - q) * d_.tail(n_ - q);
  if (q > 0) {
    x_.noalias() += J_.leftCols(q) * w_.head(q);
    u_.head(q) = w_.head(q) + d_.head(q);
    auto uq = u_.head(q);
    R_.topLeftCorner(q, q).triangularView<Eigen::Upper>().solveInPlace(uq);
  }
}

QpStatus QpSolver::dual_loop(const MatRef& CI, const VecRef& ci0) {
  while (true) {
    ++passes_;
    if (budget_exhausted()) return QpStatus::MaxIterations;
    const int p = most_violated(CI, ci0);
    if (p < 0) return QpStatus::Optimal;
    const QpStatus st = satisfy_constraint(CI, ci0, p);
    if (st != QpStatus::Optimal) return st;
  }
}

int QpSolver::most_violated(const MatRef& CI, const VecRef& ci0) {
  if (m_in_ == 0) return -1;
  s_.noalias() = CI * x_;
  s_ += ci0;
  int p = -1;
  double worst = -options_.feasibility_tol;
  for (int j = 0; j < m_in_; ++j) {
    if (is_active_in_(j) != 0) continue;
    const double v = s_(j) / row_scale(ci_norm_(j));
    if (v < worst) {
      worst = v;
      p = j;
    }
  }
  return p;
}

// Step 2 of the paper for the violated constraint p: partial steps (dropping blocking
// active constraints) until a full step makes p active.
QpStatus QpSolver::satisfy_constraint(const MatRef& CI, const VecRef& ci0, int p) {
  double up = 0.0;  // multiplier of p
  while (true) {
    compute_step(CI.row(p).transpose());
    const bool dependent = step_is_dependent();
    double t1 = kInf;
    int l = -1;
    for (int k = num_eq_active_; k < q_; ++k) {
      if (r_(k) > 0.0 && u_(k) / r_(k) < t1) {
        t1 = u_(k) / r_(k);
        l = k;
      }
    }
    double t2 = kInf;
    if (!dependent) {
      const double sp = CI.row(p).dot(x_) + ci0(p);
      t2 = -sp / d_.tail(n_ - q_).squaredNorm();
    }
    if (l < 0 && dependent) {
      blocking_ = p;
      return QpStatus::Infeasible;
    }
    const double t = std::min(t1, t2);
    if (!dependent) x_.noalias() += t * z_;
    u_.head(q_).noalias() -= t * r_.head(q_);
    up += t;
    if (!dependent && t2 <= t1) {
      add_constraint(p, up);
      return QpStatus::Optimal;
    }
    drop_constraint(l);
    if (budget_exhausted()) return QpStatus::MaxIterations;
  }
}

void QpSolver::compute_step(const StridedVecRef& np) {
  const int q = q_;
  d_.noalias() = J_.transpose() * np;
  z_.noalias() = J_.rightCols(n_ - q) * d_.tail(n_ - q);
  if (q > 0) {
    r_.head(q) = d_.head(q);
    auto rq = r_.head(q);
    R_.topLeftCorner(q, q).triangularView<Eigen::Upper>().solveInPlace(rq);
  }
}

bool QpSolver::step_is_dependent() const {
  if (q_ >= n_) return true;
  return d_.tail(n_ - q_).norm() <= options_.dependency_tol * d_.norm();
}

void QpSolver::add_constraint(int code, double u) {
  // One Householder reflection H with H d2 = beta e1 (d2 = d(q..n-1) = J2'n), applied to
  // J2 <- J2 H, so that J'n has zeros below position q; R column q is then d(0..q).
  const int m = n_ - q_;
  if (m > 1) {
    double tau = 0.0, beta = 0.0;
    auto essential = hh_.head(m - 1);
    d_.segment(q_, m).makeHouseholder(essential, tau, beta);
    J_.rightCols(m).applyHouseholderOnTheRight(essential, tau, w_.data());
    d_(q_) = beta;
  }
  R_.col(q_).head(q_ + 1) = d_.head(q_ + 1);
  active_(q_) = code;
  u_(q_) = u;
  if (code >= 0) is_active_in_(code) = 1;
  ++q_;
  ++changes_;
}

void QpSolver::drop_constraint(int position) {
  const int code = active_(position);
  if (code >= 0) is_active_in_(code) = 0;
  for (int k = position; k < q_ - 1; ++k) {
    active_(k) = active_(k + 1);
    u_(k) = u_(k + 1);
    R_.col(k).head(k + 2) = R_.col(k + 1).head(k + 2);
  }
  // R is now upper Hessenberg from column `position`: restore triangularity.
  for (int k = position; k < q_ - 1; ++k) {
    Eigen::JacobiRotation<double> rot;
    double rr = 0.0;
    rot.makeGivens(R_(k, k), R_(k + 1, k), &rr);
    R_(k, k) = rr;
    R_(k + 1, k) = 0.0;
    if (k + 1 < q_ - 1) {
      R_.middleCols(k + 1, q_ - 2 - k).applyOnTheLeft(k, k + 1, rot.adjoint());
    }
    J_.applyOnTheRight(k, k + 1, rot);
  }
  --q_;
  ++changes_;
}

const QpResult& QpSolver::finish(QpStatus status, const char* message, const VecRef& g0) {
  QpResult& res = result_;
  res.status = status;
  res.message = message;
  res.iterations = passes_;
  res.active_set_changes = changes_;
  res.blocking_index = blocking_;
  res.blocking_is_equality = blocking_eq_;
  res.x = x_;
  res.lambda_eq.setZero();
  res.lambda_in.setZero();
  res.active_in.setZero();
  res.num_active = q_;
  for (int k = 0; k < q_; ++k) {
    const int code = active_(k);
    res.active(k) = code;
    if (code < 0) {
      res.lambda_eq(-code - 1) = u_(k);
    } else {
      res.lambda_in(code) = u_(k);
      res.active_in(code) = 1;
    }
  }
  if (hessian_ok_ && g0.size() == n_) {
    w_.noalias() = G_ * x_;
    res.objective = 0.5 * x_.dot(w_) + g0.dot(x_);
  } else {
    res.objective = 0.0;
  }
  return res;
}

}  // namespace rpc::qp
