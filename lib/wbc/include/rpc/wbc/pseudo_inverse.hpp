// PseudoInverse: Moore-Penrose pseudo-inverse of a symmetric positive
// semi-definite n x n matrix A (e.g. J M^-1 J^T or J J^T) via its eigen
// decomposition A = V diag(s) V^T:
//   A^+ = V diag(1/s_i if s_i > thr, else 0) V^T,  thr = max(relative_tol * s_max, absolute_tol).
// The absolute floor matters for projected Jacobians that vanish analytically
// (e.g. a stance-foot task projected into the contact null space) and are pure
// round-off (~1e-32) numerically.
// Implementation: the steps of Eigen 3.4's SelfAdjointEigenSolver::compute
// (Householder tridiagonalization + implicit symmetric QR), called with a
// preallocated Householder workspace, because SelfAdjointEigenSolver allocates
// that workspace on every compute(). compute() is allocation-free.
#pragma once

#include <Eigen/Dense>

namespace rpc::wbc {

class PseudoInverse {
 public:
  explicit PseudoInverse(int n, double relative_tol = 1e-9, double absolute_tol = 1e-10);
  /// A: n x n symmetric (only the lower triangle is read). A_pinv: n x n.
  /// Returns false if the QR iteration did not converge (A_pinv then zero).
  bool compute(const Eigen::MatrixXd& A, Eigen::MatrixXd& A_pinv);
  int size() const { return n_; }
  /// Eigenvalues of the last compute() (ascending), size n.
  const Eigen::VectorXd& eigenvalues() const { return s_; }

 private:
  int n_;
  double tol_, abs_tol_;
  Eigen::MatrixXd V_, VS_;
  Eigen::VectorXd s_, subdiag_, hcoeffs_, work_, inv_s_;
};

}  // namespace rpc::wbc
