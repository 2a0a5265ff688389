#include "rpc/wbc/pseudo_inverse.hpp"

#include <algorithm>
#include <cmath>

namespace rpc::wbc {

PseudoInverse::PseudoInverse(int n, double relative_tol, double absolute_tol, Method method)
    : n_(n),
      tol_(relative_tol),
      abs_tol_(absolute_tol),
      method_(method),
      W_(Eigen::MatrixXd::Zero(n, n)),
      C_(Eigen::MatrixXd::Zero(n, n)),
      Z_(Eigen::MatrixXd::Zero(n, n)),
      Y_(Eigen::MatrixXd::Zero(n, n)),
      y_(Eigen::VectorXd::Zero(n)),
      t_(Eigen::VectorXd::Zero(n)),
      perm_(n),
      V_(Eigen::MatrixXd::Zero(n, n)),
      VS_(Eigen::MatrixXd::Zero(n, n)),
      s_(Eigen::VectorXd::Zero(n)),
      subdiag_(Eigen::VectorXd::Zero(n > 1 ? n - 1 : 0)),
      hcoeffs_(Eigen::VectorXd::Zero(n > 1 ? n - 1 : 0)),
      work_(Eigen::VectorXd::Zero(n)),
      inv_s_(Eigen::VectorXd::Zero(n)) {}

bool PseudoInverse::compute(const Eigen::MatrixXd& A, Eigen::MatrixXd& A_pinv) {
  if (n_ == 0) return true;
  if (n_ == 1) {
    s_(0) = A(0, 0);
    A_pinv(0, 0) = s_(0) > abs_tol_ ? 1.0 / s_(0) : 0.0;
    rank_ = s_(0) > abs_tol_ ? 1 : 0;
    return true;
  }
  if (method_ == Method::kEigen) return compute_eigen(A, A_pinv);
  compute_cholesky(A, A_pinv);
  return true;
}

void PseudoInverse::factor_cholesky(const Eigen::MatrixXd& A) {
  // Left-looking diagonally pivoted Cholesky (lower triangle of A read): step r takes the
  // largest remaining Schur-complement diagonal d(p) and forms only that column of G,
  // g_r = (A(:, p) - G(:, <r) G(p, <r)') / sqrt(d(p)) (zero on the rows already pivoted),
  // then d -= g_r.^2. O(n r^2) instead of the right-looking O(n^2 r) trailing updates (the
  // joint task: n = 25, r ~ 10). G is built in the original row order (Y_), then stored
  // in pivot order in W_ (lower trapezoidal, perm_ as before).
  const int n = n_;
  const double* a = A.data();
  double* g = Y_.data();
  double* dg = t_.data();  // Schur-complement diagonal
  double* done = y_.data();  // 1 on the rows pivoted so far
  double dmax = a[0];
  for (int i = 0; i < n; ++i) {
    dg[i] = a[i + n * i];
    dmax = std::max(dmax, dg[i]);
    done[i] = 0.0;
  }
  const double thr = std::max(tol_ * dmax, abs_tol_);
  int r = 0;
  for (; r < n; ++r) {
    int p = -1;
    for (int i = 0; i < n; ++i) {
      if (done[i] == 0.0 && (p < 0 || dg[i] > dg[p])) p = i;
    }
    if (!(dg[p] > thr)) break;
    double* __restrict gr = g + n * r;
    for (int i = 0; i < p; ++i) gr[i] = a[p + n * i];
    for (int i = p; i < n; ++i) gr[i] = a[i + n * p];
    for (int j = 0; j < r; ++j) {
      const double* __restrict gj = g + n * j;
      const double c = gj[p];
      if (c == 0.0) continue;
      for (int i = 0; i < n; ++i) gr[i] -= c * gj[i];
    }
    const double piv = std::sqrt(dg[p]);
    done[p] = 1.0;
    for (int i = 0; i < n; ++i) {
      if (done[i] != 0.0) {
        gr[i] = 0.0;
      } else {
        gr[i] /= piv;
        dg[i] -= gr[i] * gr[i];
      }
    }
    gr[p] = piv;
    perm_[r] = p;
  }
  rank_ = r;
  int k = r;
  for (int i = 0; i < n; ++i) {
    if (done[i] == 0.0) perm_[k++] = i;
  }
  if (r == 0) return;
  double* w = W_.data();
  for (int j = 0; j < r; ++j) {
    const double* gj = g + n * j;
    for (int i = 0; i < n; ++i) w[i + n * j] = gj[perm_[i]];
  }
  if (r < n) {  // C = G'G = K K' (K in C_'s lower triangle, C_ is n x n)
    double* c = C_.data();
    for (int j = 0; j < r; ++j) {
      for (int i = j; i < r; ++i) {
        double acc = 0.0;
        const double* gi = g + n * i;
        const double* gj = g + n * j;
        for (int l = 0; l < n; ++l) acc += gi[l] * gj[l];
        c[i + n * j] = acc;
      }
    }
    for (int j = 0; j < r; ++j) {  // in-place Cholesky of the r x r block (lower)
      double* cj = c + n * j;
      for (int l = 0; l < j; ++l) {
        const double* __restrict cl = c + n * l;
        double* __restrict cjj = cj;
        const double f = cl[j];
        for (int i = j; i < r; ++i) cjj[i] -= f * cl[i];
      }
      const double d = std::sqrt(cj[j]);
      cj[j] = d;
      for (int i = j + 1; i < r; ++i) cj[i] /= d;
    }
  }
}

int PseudoInverse::compute_factor(const Eigen::MatrixXd& A, Eigen::MatrixXd& F) {
  // A^+ = F F', F = P G^-T (full rank) or P G C^-1 (rank r < n), see compute_cholesky.
  const int n = n_;
  if (n == 0) {
    rank_ = 0;
    return 0;
  }
  if (method_ == Method::kEigen) {
    if (!compute_eigen(A, Y_)) {
      rank_ = 0;
      return 0;
    }
    int r = 0;
    for (int i = 0; i < n; ++i) {
      if (inv_s_(i) > 0.0) F.col(r++) = V_.col(i) * std::sqrt(inv_s_(i));
    }
    return r;
  }
  if (n == 1) {
    s_(0) = A(0, 0);
    rank_ = s_(0) > abs_tol_ ? 1 : 0;
    if (rank_ == 1) F(0, 0) = 1.0 / std::sqrt(s_(0));
    return rank_;
  }
  factor_cholesky(A);
  const int r = rank_;
  if (r == 0) return 0;
  const double* w = W_.data();
  double* z = Z_.data();  // n x n workspace
  if (r == n) {  // Ginv = G^-1 (lower), column by column; F(perm[i], k) = Ginv(k, i)
    for (int j = 0; j < n; ++j) {
      double* x = z + n * j;
      for (int i = 0; i < n; ++i) x[i] = 0.0;
      x[j] = 1.0;
      for (int k = j; k < n; ++k) {
        const double* __restrict gk = w + n * k;  // W_ and Z_: distinct matrices
        double* __restrict xx = x;
        const double xk = xx[k] / gk[k];
        xx[k] = xk;
        for (int i = k + 1; i < n; ++i) xx[i] -= xk * gk[i];
      }
    }
    for (int k = 0; k < n; ++k) {
      for (int i = 0; i < n; ++i) F(perm_[i], k) = z[k + n * i];
    }
    return r;
  }
  // Z' = C^-1 G' = K^-T K^-1 G': for each row i of G, y = K^-1 g_i, then K^-T y.
  const double* c = C_.data();
  for (int i = 0; i < n; ++i) {
    double* y = z + n * i;  // column i of Z' (length r), in Z_'s column i
    for (int j = 0; j < r; ++j) y[j] = w[i + n * j];
    for (int j = 0; j < r; ++j) {  // forward: K y = g
      const double* kj = c + n * j;
      const double yj = y[j] / kj[j];
      y[j] = yj;
      for (int l = j + 1; l < r; ++l) y[l] -= yj * kj[l];
    }
    for (int j = r - 1; j >= 0; --j) {  // backward: K' y = y
      const double* kj = c + n * j;
      double acc = y[j];
      for (int l = j + 1; l < r; ++l) acc -= kj[l] * y[l];
      y[j] = acc / kj[j];
    }
  }
  for (int j = 0; j < r; ++j) {
    for (int i = 0; i < n; ++i) F(perm_[i], j) = z[j + n * i];
  }
  return r;
}

void PseudoInverse::compute_cholesky(const Eigen::MatrixXd& A, Eigen::MatrixXd& A_pinv) {
  const int n = n_;
  factor_cholesky(A);
  const int r = rank_;
  A_pinv.setZero();
  if (r == 0) return;
  auto G = W_.leftCols(r);
  if (r == n) {  // full rank: A^-1 = P G^-T G^-1 P'
    auto Ginv = Z_.topLeftCorner(n, n);
    Ginv.setIdentity();
    G.triangularView<Eigen::Lower>().solveInPlace(Ginv);
    auto inv = C_.topLeftCorner(n, n);
    inv.noalias() = Ginv.transpose() * Ginv;
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) A_pinv(perm_[i], perm_[j]) = inv(i, j);
    }
    return;
  }
  // A^+ = P Z Z' P', Z = G C^-1
  auto K = C_.topLeftCorner(r, r).triangularView<Eigen::Lower>();
  auto Zt = Z_.topLeftCorner(r, n);
  Zt = G.transpose();
  K.solveInPlace(Zt);
  K.transpose().solveInPlace(Zt);
  auto ZZt = Y_.topLeftCorner(n, n);
  ZZt.noalias() = Zt.transpose() * Zt;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) A_pinv(perm_[i], perm_[j]) = ZZt(i, j);
  }
}

void PseudoInverse::factor(const Eigen::MatrixXd& A) {
  if (method_ == Method::kEigen) {
    compute(A, Y_);  // Y_ holds A^+ afterwards
    return;
  }
  if (n_ == 0) {
    rank_ = 0;
    return;
  }
  factor_cholesky(A);
}

void PseudoInverse::apply(const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::Ref<Eigen::VectorXd> x) {
  if (method_ == Method::kEigen) {
    x.noalias() = Y_ * b;
    return;
  }
  const int n = n_, r = rank_;
  if (r == 0) {
    x.setZero();
    return;
  }
  for (int i = 0; i < n; ++i) y_[i] = b[perm_[i]];
  auto G = W_.leftCols(r);
  if (r == n) {  // G G' y = P' b
    G.triangularView<Eigen::Lower>().solveInPlace(y_);
    G.triangularView<Eigen::Lower>().transpose().solveInPlace(y_);
  } else {  // y = G C^-2 G' P' b
    auto t = t_.head(r);
    t.noalias() = G.transpose() * y_;
    auto K = C_.topLeftCorner(r, r).triangularView<Eigen::Lower>();
    for (int rep = 0; rep < 2; ++rep) {
      K.solveInPlace(t);
      K.transpose().solveInPlace(t);
    }
    y_.noalias() = G * t;
  }
  for (int i = 0; i < n; ++i) x[perm_[i]] = y_[i];
}

bool PseudoInverse::compute_eigen(const Eigen::MatrixXd& A, Eigen::MatrixXd& A_pinv) {
  // Scale to [-1, 1] (as SelfAdjointEigenSolver does) to avoid over/underflow.
  V_ = A.triangularView<Eigen::Lower>();
  double scale = V_.cwiseAbs().maxCoeff();
  if (scale == 0.0) scale = 1.0;
  V_.triangularView<Eigen::Lower>() /= scale;
  Eigen::internal::tridiagonalization_inplace(V_, hcoeffs_);
  s_ = V_.diagonal();
  subdiag_ = V_.diagonal<-1>();
  Eigen::HouseholderSequence<Eigen::MatrixXd, Eigen::VectorXd> Q(V_, hcoeffs_);
  Q.setLength(n_ - 1).setShift(1);
  Q.evalTo(V_, work_);  // in place, with our workspace
  const Eigen::ComputationInfo info =
      Eigen::internal::computeFromTridiagonal_impl(s_, subdiag_, 30, true, V_);
  if (info != Eigen::Success) {
    A_pinv.setZero();
    return false;
  }
  s_ *= scale;
  const double smax = s_.cwiseAbs().maxCoeff();
  const double thr = std::max(tol_ * smax, abs_tol_);
  rank_ = 0;
  for (int i = 0; i < n_; ++i) {
    inv_s_(i) = s_(i) > thr ? 1.0 / s_(i) : 0.0;
    rank_ += s_(i) > thr ? 1 : 0;
  }
  VS_.noalias() = V_ * inv_s_.asDiagonal();
  A_pinv.noalias() = VS_ * V_.transpose();
  return true;
}

}  // namespace rpc::wbc
