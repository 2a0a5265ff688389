// TreeInverse: M^-1 of a kinematic tree's joint-space inertia matrix from its
// sparse L'L factorisation (Featherstone, RBDA section 6.5).
//
// M(i, j) != 0 only when one of i, j is an ancestor of the other (dof_parent()
// chain). Then M = L' L with L lower triangular and L(i, j) != 0 only for j an
// ancestor of i or j = i (no fill-in), X = L^-1 has the same pattern, and
// M^-1 = X X' = sum_k x_k x_k' where x_k (column k of X) is non-zero on the
// descendants of k only. Cost: sum of depth^2 (factor and X) plus
// sum_k |descendants(k)|^2 / 2 (the product), against n^3 / 2 for a dense
// Cholesky, triangular inverse and product (humanoid, n = 33: about a fifth).
//
// compute() checks the pattern first (every entry of M's lower triangle off the
// ancestor pattern must be exactly 0) and returns false, without touching Minv,
// when it does not hold or a pivot is not positive: the caller then uses a dense
// factorisation. Sizes fixed at construction; compute() never allocates.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace rpc::wbc {

class TreeInverse {
 public:
  /// dof_parent[i] < i (or -1 at a root) for every i; otherwise valid() is false.
  explicit TreeInverse(const std::vector<int>& dof_parent);

  bool valid() const { return valid_; }
  int size() const { return n_; }

  /// Minv = M^-1 (full, symmetric; n x n, sized by the caller). False: M is not
  /// tree-structured or not positive definite (Minv untouched).
  bool compute(const Eigen::MatrixXd& M, Eigen::MatrixXd& Minv);

 private:
  int n_ = 0;
  bool valid_ = false;
  std::vector<int> anc_, anc_off_;    ///< proper ancestors of i, nearest first: anc_[anc_off_[i] ..]
  std::vector<int> desc_, desc_off_;  ///< descendants of k and k itself, ascending
  std::vector<int> desc_end_;         ///< k + their number when they are k, k+1, ..; else -1
  std::vector<int> off_pattern_;      ///< linear indices (column-major) of the lower-triangle zeros
  Eigen::MatrixXd U_;                 ///< U_(j, i) = L(i, j): row i of L in column i (contiguous)
  Eigen::MatrixXd X_;                 ///< X = L^-1 (lower, tree pattern)
};

}  // namespace rpc::wbc
