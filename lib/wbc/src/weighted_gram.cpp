#include "rpc/wbc/weighted_gram.hpp"

#include <cassert>

namespace rpc::wbc {

WeightedGram::WeightedGram(int max_rows, int nv)
    : nv_(nv),
      cols_(nv),
      row_col_(max_rows),
      Jc_(Eigen::MatrixXd::Zero(max_rows, nv)),
      WJc_(Eigen::MatrixXd::Zero(max_rows, nv)),
      Gc_(Eigen::MatrixXd::Zero(nv, nv)),
      gc_(Eigen::VectorXd::Zero(nv)) {}

void WeightedGram::add(const Eigen::MatrixXd& J, const Eigen::Ref<const Eigen::VectorXd>& w,
                       const Eigen::Ref<const Eigen::VectorXd>& r, Eigen::Ref<Eigen::MatrixXd> G,
                       Eigen::Ref<Eigen::VectorXd> g, double scale) {
  const int d = static_cast<int>(J.rows());
  assert(d <= Jc_.rows() && J.cols() == nv_);
  // Non-zero columns, and per row its single non-zero column (or -1 / -2 for none / several).
  int k = 0;
  for (int i = 0; i < d; ++i) row_col_[i] = -1;
  bool selection = true;
  std::vector<int>& rc = row_col_;
  for (int c = 0; c < nv_; ++c) {
    const double* col = J.data() + static_cast<Eigen::Index>(c) * d;
    int nnz = 0;
    for (int i = 0; i < d; ++i) {
      if (col[i] != 0.0) {
        ++nnz;
        rc[i] = rc[i] == -1 ? c : -2;
      }
    }
    if (nnz > 0) cols_[k++] = c;
    selection = selection && nnz <= 1;
  }
  for (int i = 0; i < d && selection; ++i) selection = rc[i] != -2;
  if (selection) {  // one entry per row, distinct columns: diagonal terms only
    for (int i = 0; i < d; ++i) {
      const int c = rc[i];
      if (c < 0) continue;
      const double j = J(i, c), wi = scale * w[i];
      G(c, c) += wi * j * j;
      g[c] += wi * j * r[i];
    }
    return;
  }
  auto Jc = Jc_.topLeftCorner(d, k);
  auto WJc = WJc_.topLeftCorner(d, k);
  for (int a = 0; a < k; ++a) {
    Jc.col(a) = J.col(cols_[a]);
    WJc.col(a) = (scale * w.array() * Jc.col(a).array()).matrix();
  }
  auto gc = gc_.head(k);
  gc.noalias() = WJc.transpose() * r;
  if (d <= kFewRows) {
    // A few rows (3-D tasks): the k (k+1) / 2 dot products of length d directly;
    // a GEMM with inner dimension 3 spends more on packing than on the products.
    const double* Jp = Jc_.data();
    const double* Wp = WJc_.data();
    const Eigen::Index ld = Jc_.rows();
    for (int b = 0; b < k; ++b) {
      for (int a = 0; a <= b; ++a) {
        double v = 0.0;
        for (int i = 0; i < d; ++i) v += Jp[i + ld * a] * Wp[i + ld * b];
        G(cols_[a], cols_[b]) += v;
        if (a != b) G(cols_[b], cols_[a]) += v;
      }
      g[cols_[b]] += gc[b];
    }
    return;
  }
  auto Gc = Gc_.topLeftCorner(k, k);
  Gc.noalias() = Jc.transpose() * WJc;
  for (int b = 0; b < k; ++b) {
    for (int a = 0; a < k; ++a) G(cols_[a], cols_[b]) += Gc(a, b);
    g[cols_[b]] += gc[b];
  }
}

}  // namespace rpc::wbc
