#include "rpc/mpc/block_row_qp.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace rpc::mpc {

using rpc::qp::QpStatus;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

BlockRowQpSolver::BlockRowQpSolver(int max_variables, int max_rows,
                                   const BlockRowQpOptions& options)
    : max_n_(max_variables), max_m_(max_rows), options_(options) {
  if (max_variables < 1 || max_rows < 0) {
    throw std::invalid_argument(
        "rpc::mpc::BlockRowQpSolver: max_variables must be >= 1 and "
        "max_rows >= 0");
  }
  Y_ = Eigen::MatrixXd::Zero(max_n_, max_n_);
  M_ = Eigen::MatrixXd::Zero(max_n_, max_n_);
  for (Eigen::VectorXd* v : {&x0_, &w_, &z_, &v_, &t_, &r_, &lam_, &work_}) {
    *v = Eigen::VectorXd::Zero(max_n_);
  }
  row_norm_ = Eigen::VectorXd::Zero(max_m_);
  active_ = Eigen::VectorXi::Zero(max_n_);
  active_offset_ = Eigen::VectorXi::Zero(max_n_);
  res_.x = Eigen::VectorXd::Zero(max_n_);
  res_.lambda = Eigen::VectorXd::Zero(max_m_);
  res_.active.assign(static_cast<std::size_t>(max_m_), 0);
}

bool BlockRowQpSolver::inputs_ok(const LowerRef& H, const Eigen::Ref<const Eigen::VectorXd>& g,
                                 const QpRows& rows) const {
  const int n = static_cast<int>(H.rows());
  if (n < 1 || n > max_n_ || H.cols() != n || g.size() != n) return false;
  if (rows.count < 0 || rows.count > max_m_ || rows.count > rows.capacity()) return false;
  if (!g.allFinite()) return false;  // H: a NaN / Inf in its lower triangle reaches diag(L)
  for (int i = 0; i < rows.count; ++i) {
    const int o = rows.offset(i), w = rows.width(i);
    if (w < 1 || w > 6 || o < 0 || o + w > n) return false;
    if (!rows.coeff.col(i).head(w).allFinite() || !std::isfinite(rows.lower(i))) return false;
  }
  return true;
}

double BlockRowQpSolver::row_dot(const QpRows& rows, int i, const Eigen::VectorXd& u) const {
  const int o = rows.offset(i), w = rows.width(i);
  return rows.coeff.col(i).head(w).dot(u.segment(o, w));
}

void BlockRowQpSolver::solve_lower_sparse(const LowerRef& L, const QpRows& rows, int i) {
  const int o = rows.offset(i), w = rows.width(i), tail = n_ - o;
  w_.head(o).setZero();
  w_.segment(o, tail).setZero();
  w_.segment(o, w) = rows.coeff.col(i).head(w);
  L.bottomRightCorner(tail, tail).triangularView<Eigen::Lower>().solveInPlace(w_.segment(o, tail));
}

void BlockRowQpSolver::project_on_active(const LowerRef& /*L*/, int offset) {
  // v = Y'w (both vectors are zero above their offsets), t = M^-1 v, r = M^-T t,
  // work = w - Y r: the part of w orthogonal to range(Y); |work|^2 = |w|^2 - |t|^2 = a_p'z.
  for (int j = 0; j < q_; ++j) {
    const int s = std::max(active_offset_(j), offset);
    v_(j) = Y_.col(j).segment(s, n_ - s).dot(w_.segment(s, n_ - s));
  }
  const auto M = M_.topLeftCorner(q_, q_);
  t_.head(q_) = v_.head(q_);
  M.triangularView<Eigen::Lower>().solveInPlace(t_.head(q_));
  r_.head(q_) = t_.head(q_);
  M.transpose().triangularView<Eigen::Upper>().solveInPlace(r_.head(q_));
  work_.head(n_) = w_.head(n_);
  work_.head(n_).noalias() -= Y_.topLeftCorner(n_, q_) * r_.head(q_);
}

bool BlockRowQpSolver::append_active(int row, int offset) {
  const double d = work_.head(n_).squaredNorm();
  if (!(d > options_.dependency_tol * w_.head(n_).squaredNorm()) || q_ >= n_) return false;
  Y_.col(q_).head(n_) = w_.head(n_);
  M_.row(q_).head(q_) = t_.head(q_).transpose();
  M_(q_, q_) = std::sqrt(d);
  active_(q_) = row;
  active_offset_(q_) = offset;
  res_.active[static_cast<std::size_t>(row)] = 1;
  ++q_;
  ++changes_;
  return true;
}

void BlockRowQpSolver::drop_active(int k) {
  res_.active[static_cast<std::size_t>(active_(k))] = 0;
  for (int j = k; j + 1 < q_; ++j) {
    Y_.col(j).head(n_) = Y_.col(j + 1).head(n_);
    active_(j) = active_(j + 1);
    active_offset_(j) = active_offset_(j + 1);
    lam_(j) = lam_(j + 1);
    M_.row(j).head(j + 2) = M_.row(j + 1).head(j + 2);
  }
  // Rows k..q-2 now reach one column past the diagonal: rotate column pairs (i, i+1).
  for (int i = k; i + 1 < q_; ++i) {
    const double a = M_(i, i), b = M_(i, i + 1), rho = std::hypot(a, b);
    const double c = rho > 0.0 ? a / rho : 1.0, s = rho > 0.0 ? b / rho : 0.0;
    for (int row = i; row + 1 < q_; ++row) {
      const double x1 = M_(row, i), x2 = M_(row, i + 1);
      M_(row, i) = c * x1 + s * x2;
      M_(row, i + 1) = -s * x1 + c * x2;
    }
    M_(i, i + 1) = 0.0;
  }
  --q_;
  ++changes_;
}

void BlockRowQpSolver::multipliers_from_equalities(const QpRows& rows) {
  // lambda = S^-1 (b_A - A_A u0), S = M M'.
  for (int j = 0; j < q_; ++j) lam_(j) = rows.lower(active_(j)) - row_dot(rows, active_(j), x0_);
  const auto M = M_.topLeftCorner(q_, q_);
  M.triangularView<Eigen::Lower>().solveInPlace(lam_.head(q_));
  M.transpose().triangularView<Eigen::Upper>().solveInPlace(lam_.head(q_));
}

void BlockRowQpSolver::warm_start(const LowerRef& L, const QpRows& rows, const std::uint8_t* warm) {
  for (int i = 0; i < m_ && q_ < n_; ++i) {
    if (!warm[i]) continue;
    solve_lower_sparse(L, rows, i);
    project_on_active(L, rows.offset(i));
    append_active(i, rows.offset(i));  // skipped when dependent on the rows already taken
  }
  if (q_ == 0) return;
  for (;;) {
    multipliers_from_equalities(rows);
    int worst = -1;
    double most_negative = 0.0;
    for (int j = 0; j < q_; ++j) {
      if (lam_(j) < most_negative) {
        most_negative = lam_(j);
        worst = j;
      }
    }
    if (worst < 0) break;
    drop_active(worst);
    if (q_ == 0) return;
  }
  // x = u0 + H^-1 A_A' lambda = u0 + L^-T Y lambda.
  work_.head(n_).noalias() = Y_.topLeftCorner(n_, q_) * lam_.head(q_);
  L.transpose().triangularView<Eigen::Upper>().solveInPlace(work_.head(n_));
  res_.x.head(n_) = x0_.head(n_) + work_.head(n_);
}

int BlockRowQpSolver::most_violated(const QpRows& rows) const {
  int p = -1;
  double worst = -options_.feasibility_tol;
  for (int i = 0; i < m_; ++i) {
    if (res_.active[static_cast<std::size_t>(i)]) continue;
    const double s = (row_dot(rows, i, res_.x) - rows.lower(i)) / row_norm_(i);
    if (s < worst) {
      worst = s;
      p = i;
    }
  }
  return p;
}

QpStatus BlockRowQpSolver::add_row(const LowerRef& L, const QpRows& rows, int p) {
  const int op = rows.offset(p);
  solve_lower_sparse(L, rows, p);
  const double w2 = w_.head(n_).squaredNorm();
  double lam_p = 0.0;
  for (;;) {
    if (changes_ > options_.max_iterations) return QpStatus::MaxIterations;
    project_on_active(L, op);
    const double d = work_.head(n_).squaredNorm();  // = a_p' z
    const bool independent = d > options_.dependency_tol * w2;
    z_.head(n_) = work_.head(n_);
    L.transpose().triangularView<Eigen::Upper>().solveInPlace(z_.head(n_));
    const double slack = row_dot(rows, p, res_.x) - rows.lower(p);
    const double t2 = independent ? -slack / d : kInf;  // full step: row p becomes active
    double t1 = kInf;                                   // partial step: an active row leaves
    int k = -1;
    for (int j = 0; j < q_; ++j) {
      if (r_(j) > 0.0 && lam_(j) / r_(j) < t1) {
        t1 = lam_(j) / r_(j);
        k = j;
      }
    }
    if (t1 == kInf && t2 == kInf) return QpStatus::Infeasible;
    const double step = std::min(t1, t2);
    if (independent) res_.x.head(n_) += step * z_.head(n_);
    lam_.head(q_) -= step * r_.head(q_);
    lam_p += step;
    if (t2 <= t1) {
      append_active(p, op);
      lam_(q_ - 1) = lam_p;
      return QpStatus::Optimal;
    }
    drop_active(k);
  }
}

const BlockRowQpResult& BlockRowQpSolver::finish(QpStatus status, const char* message,
                                                 const LowerRef& L,
                                                 const Eigen::Ref<const Eigen::VectorXd>& g) {
  res_.status = status;
  res_.message = message;
  res_.n = n_;
  res_.m = m_;
  res_.num_active = q_;
  res_.active_set_changes = changes_;
  res_.lambda.head(m_).setZero();
  for (int j = 0; j < q_; ++j) res_.lambda(active_(j)) = lam_(j);
  if (status != QpStatus::InvalidInput && status != QpStatus::NotPositiveDefinite) {
    work_.head(n_).noalias() = L.transpose().triangularView<Eigen::Upper>() * res_.x.head(n_);
    res_.objective = 0.5 * work_.head(n_).squaredNorm() + g.dot(res_.x.head(n_));
  } else {
    res_.objective = 0.0;
  }
  return res_;
}

const BlockRowQpResult& BlockRowQpSolver::solve(Eigen::Ref<Eigen::MatrixXd> H,
                                                const Eigen::Ref<const Eigen::VectorXd>& g,
                                                const QpRows& rows, const std::uint8_t* warm) {
  q_ = 0;
  changes_ = 0;
  res_.iterations = 0;
  n_ = static_cast<int>(std::min<Eigen::Index>(H.rows(), max_n_));
  m_ = std::max(0, std::min(rows.count, max_m_));
  std::fill(res_.active.begin(), res_.active.end(), 0);
  if (!inputs_ok(H, g, rows)) {
    n_ = 0;
    m_ = 0;
    return finish(QpStatus::InvalidInput, "size mismatch or non-finite input", H, g);
  }
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(H);  // in place: H's lower triangle becomes L
  const auto diag = H.diagonal();
  if (llt.info() != Eigen::Success || !diag.allFinite() ||
      !(diag.minCoeff() > 1e-12 * diag.maxCoeff())) {
    return finish(QpStatus::NotPositiveDefinite, "Cholesky of H failed", H, g);
  }
  const auto L = H.triangularView<Eigen::Lower>();
  x0_.head(n_) = -g;
  L.solveInPlace(x0_.head(n_));
  H.transpose().triangularView<Eigen::Upper>().solveInPlace(x0_.head(n_));
  res_.x.head(n_) = x0_.head(n_);
  for (int i = 0; i < m_; ++i) {
    const double nrm = rows.coeff.col(i).head(rows.width(i)).norm();
    row_norm_(i) = nrm > 0.0 ? nrm : 1.0;
  }
  if (warm != nullptr) warm_start(H, rows, warm);
  for (;;) {
    ++res_.iterations;
    const int p = most_violated(rows);
    if (p < 0) return finish(QpStatus::Optimal, "optimal", H, g);
    const QpStatus s = add_row(H, rows, p);
    if (s == QpStatus::Infeasible) return finish(s, "constraints are infeasible", H, g);
    if (s == QpStatus::MaxIterations) return finish(s, "iteration budget exhausted", H, g);
  }
}

}  // namespace rpc::mpc
