#include "rpc/wbc/tree_inverse.hpp"

#include <cmath>

namespace rpc::wbc {

TreeInverse::TreeInverse(const std::vector<int>& dof_parent)
    : n_(static_cast<int>(dof_parent.size())) {
  const int n = n_;
  valid_ = true;
  for (int i = 0; i < n; ++i) valid_ = valid_ && dof_parent[i] >= -1 && dof_parent[i] < i;
  if (!valid_) return;
  std::vector<char> is_anc(static_cast<std::size_t>(n) * n, 0);  // (i, j): j ancestor of i
  anc_off_.assign(n + 1, 0);
  for (int i = 0; i < n; ++i) {
    anc_off_[i] = static_cast<int>(anc_.size());
    for (int j = dof_parent[i]; j >= 0; j = dof_parent[j]) {
      anc_.push_back(j);
      is_anc[static_cast<std::size_t>(i) * n + j] = 1;
    }
  }
  anc_off_[n] = static_cast<int>(anc_.size());
  desc_off_.assign(n + 1, 0);
  for (int k = 0; k < n; ++k) {
    desc_off_[k] = static_cast<int>(desc_.size());
    desc_.push_back(k);
    for (int i = k + 1; i < n; ++i) {
      if (is_anc[static_cast<std::size_t>(i) * n + k]) desc_.push_back(i);
    }
  }
  desc_off_[n] = static_cast<int>(desc_.size());
  desc_end_.assign(n, -1);  // depth-first numbering: the descendants of k are k+1 .. k+size-1
  for (int k = 0; k < n; ++k) {
    const int size = desc_off_[k + 1] - desc_off_[k];
    bool contiguous = true;
    for (int t = 0; t < size; ++t) contiguous = contiguous && desc_[desc_off_[k] + t] == k + t;
    if (contiguous) desc_end_[k] = k + size;
  }
  for (int j = 0; j < n; ++j) {
    for (int i = j + 1; i < n; ++i) {
      if (!is_anc[static_cast<std::size_t>(i) * n + j]) off_pattern_.push_back(i + n * j);
    }
  }
  U_ = Eigen::MatrixXd::Zero(n, n);
  X_ = Eigen::MatrixXd::Zero(n, n);
}

bool TreeInverse::compute(const Eigen::MatrixXd& M, Eigen::MatrixXd& Minv) {
  if (!valid_) return false;
  const int n = n_;
  const double* m = M.data();
  for (const int idx : off_pattern_) {
    if (m[idx] != 0.0) return false;
  }
  const int* anc = anc_.data();
  // U_(j, i) = M(i, j) on the pattern (j = i or an ancestor of i).
  for (int i = 0; i < n; ++i) {
    double* ui = &U_(0, i);
    ui[i] = M(i, i);
    for (int t = anc_off_[i]; t < anc_off_[i + 1]; ++t) ui[anc[t]] = M(i, anc[t]);
  }
  // M = L' L, leaves first (RBDA table 6.3): row k of L, then the Schur update of its ancestors.
  for (int k = n - 1; k >= 0; --k) {
    double* uk = &U_(0, k);
    if (!(uk[k] > 0.0)) return false;
    const double d = std::sqrt(uk[k]);
    uk[k] = d;
    const int a0 = anc_off_[k], a1 = anc_off_[k + 1];
    for (int t = a0; t < a1; ++t) uk[anc[t]] /= d;
    for (int a = a0; a < a1; ++a) {
      const int i = anc[a];
      const double hki = uk[i];
      double* ui = &U_(0, i);
      ui[i] -= hki * hki;
      for (int b = a + 1; b < a1; ++b) ui[anc[b]] -= hki * uk[anc[b]];
    }
  }
  // X = L^-1 (same pattern), rows root first: X(i, j) = -X(i, i) sum_m L(i, m) X(m, j), m on
  // the chain from parent(i) up to j.
  double* x = X_.data();
  for (int i = 0; i < n; ++i) {
    const double* li = &U_(0, i);
    const double xii = 1.0 / li[i];
    x[i + static_cast<std::ptrdiff_t>(n) * i] = xii;
    const int a0 = anc_off_[i], a1 = anc_off_[i + 1];
    for (int t = a0; t < a1; ++t) {
      const int j = anc[t];
      const double* xj = x + static_cast<std::ptrdiff_t>(n) * j;
      double s = 0.0;
      for (int u = a0; u <= t; ++u) s += li[anc[u]] * xj[anc[u]];
      x[i + static_cast<std::ptrdiff_t>(n) * j] = -xii * s;
    }
  }
  // M^-1 = X X' = sum_k x_k x_k', x_k non-zero on the descendants of k (lower triangle).
  Minv.setZero();
  const int* desc = desc_.data();
  for (int k = 0; k < n; ++k) {
    const double* xk = x + static_cast<std::ptrdiff_t>(n) * k;
    const int e = desc_end_[k];
    if (e >= 0) {  // contiguous descendants: column segments
      for (int q = k; q < e; ++q) {
        Eigen::Map<Eigen::VectorXd>(&Minv(q, q), e - q).noalias() +=
            xk[q] * Eigen::Map<const Eigen::VectorXd>(xk + q, e - q);
      }
      continue;
    }
    const int d0 = desc_off_[k], d1 = desc_off_[k + 1];
    for (int a = d0; a < d1; ++a) {
      const int q = desc[a];
      const double xq = xk[q];
      double* mq = &Minv(0, q);
      for (int b = a; b < d1; ++b) mq[desc[b]] += xk[desc[b]] * xq;
    }
  }
  for (int j = 0; j < n; ++j) {
    for (int i = j + 1; i < n; ++i) Minv(j, i) = Minv(i, j);
  }
  return true;
}

}  // namespace rpc::wbc
