#include "rpc/wbc/pseudo_inverse.hpp"

#include <algorithm>

namespace rpc::wbc {

PseudoInverse::PseudoInverse(int n, double relative_tol, double absolute_tol)
    : n_(n),
      tol_(relative_tol),
      abs_tol_(absolute_tol),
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
    return true;
  }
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
  for (int i = 0; i < n_; ++i) inv_s_(i) = s_(i) > thr ? 1.0 / s_(i) : 0.0;
  VS_.noalias() = V_ * inv_s_.asDiagonal();
  A_pinv.noalias() = VS_ * V_.transpose();
  return true;
}

}  // namespace rpc::wbc
