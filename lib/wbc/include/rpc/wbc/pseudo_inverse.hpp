// PseudoInverse: Moore-Penrose pseudo-inverse of a symmetric positive
// semi-definite n x n matrix A (e.g. J M^-1 J^T or J J^T) via its eigen
// decomposition A = V diag(s) V^T:
//   A^+ = V diag(1/s_i if s_i > thr, else 0) V^T,  thr = max(relative_tol * s_max, absolute_tol).
// The absolute floor matters for projected Jacobians that vanish analytically
// (e.g. a stance-foot task projected into the contact null space) and are pure
// round-off (~1e-32) numerically.
// Two methods (same A^+ whenever the spectrum has a gap around the threshold,
// which is the WBIC case: projected Jacobians are either well conditioned or
// vanish analytically; tested on random rank-deficient matrices):
//  * kPivotedCholesky (default): diagonally pivoted Cholesky P' A P = G G'
//    stopped when the largest remaining pivot is <= max(relative_tol * max diag(A),
//    absolute_tol), G d x r (r the rank found); then A^+ = P Z Z' P' with
//    Z = G (G'G)^-1, exact for A = (P G)(P G)'. O(d r^2 + d^2 r): a 25 x 25
//    matrix of rank 10 (WBIC's joint task) costs ~15 k flops instead of ~150 k.
//  * kEigen: the eigen decomposition above; the steps of Eigen 3.4's
//    SelfAdjointEigenSolver::compute (Householder tridiagonalization + implicit
//    symmetric QR) with a preallocated workspace (SelfAdjointEigenSolver
//    allocates it on every compute()).
// compute() is allocation-free.
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace rpc::wbc {

class PseudoInverse {
 public:
  enum class Method { kPivotedCholesky, kEigen };
  explicit PseudoInverse(int n, double relative_tol = 1e-9, double absolute_tol = 1e-10,
                         Method method = Method::kPivotedCholesky);
  /// A: n x n symmetric (only the lower triangle is read). A_pinv: n x n.
  /// Returns false if the QR iteration did not converge (A_pinv then zero).
  bool compute(const Eigen::MatrixXd& A, Eigen::MatrixXd& A_pinv);
  int size() const { return n_; }
  /// A^+ = F F' with F n x r (r = rank, returned): F's first r columns are written (F is
  /// n x n, sized by the caller). Same thresholds as compute(). For symmetric low-rank
  /// updates X A^+ X' = (X F)(X F)' (WBIC's projectors).
  int compute_factor(const Eigen::MatrixXd& A, Eigen::MatrixXd& F);
  /// Factorises A (as compute() does) without forming A^+; then apply(b, x)
  /// gives x = A^+ b in O(n r) (kPivotedCholesky). For callers that only need
  /// A^+ times a few vectors (WBIC's last task).
  void factor(const Eigen::MatrixXd& A);
  /// x = A^+ b for the A of the last factor() (or compute() with kEigen).
  void apply(const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::Ref<Eigen::VectorXd> x);
  /// kEigen: eigenvalues of the last compute() (ascending), size n.
  const Eigen::VectorXd& eigenvalues() const { return s_; }
  /// Rank found by the last compute().
  int rank() const { return rank_; }

 private:
  bool compute_eigen(const Eigen::MatrixXd& A, Eigen::MatrixXd& A_pinv);
  void compute_cholesky(const Eigen::MatrixXd& A, Eigen::MatrixXd& A_pinv);
  void factor_cholesky(const Eigen::MatrixXd& A);

  int n_;
  double tol_, abs_tol_;
  Method method_;
  int rank_ = 0;
  Eigen::MatrixXd W_, C_, Z_, Y_;
  Eigen::VectorXd y_, t_;
  std::vector<int> perm_;
  Eigen::MatrixXd V_, VS_;
  Eigen::VectorXd s_, subdiag_, hcoeffs_, work_, inv_s_;
};

}  // namespace rpc::wbc
