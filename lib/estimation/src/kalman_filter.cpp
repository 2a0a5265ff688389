#include "rpc/estimation/kalman_filter.hpp"

#include <cassert>
#include <stdexcept>

namespace rpc::estimation {

KalmanFilter::KalmanFilter(int num_states) : n_(num_states) {
  if (num_states < 1 || num_states > kMaxStates)
    throw std::invalid_argument("KalmanFilter: bad state size");
  x_.setZero(n_);
  P_.setIdentity(n_, n_);
  K_.setZero(n_, 1);
}

void KalmanFilter::reset(const KfVector& x0, const KfMatrix& P0) {
  assert(x0.size() == n_ && P0.rows() == n_ && P0.cols() == n_);
  x_ = x0;
  P_ = P0;
}

void KalmanFilter::predict(const KfMatrix& A, const KfVector& b, const KfMatrix& Q) {
  assert(A.rows() == n_ && A.cols() == n_ && b.size() == n_ && Q.rows() == n_);
  x_ = A * x_ + b;
  P_ = A * P_ * A.transpose() + Q;
  IKH_ = 0.5 * (P_ + P_.transpose());
  P_ = IKH_;
}

bool KalmanFilter::update(const KfObsMatrix& H, const KfMeasVector& y, const KfMeasMatrix& R) {
  assert(H.cols() == n_ && H.rows() == y.size() && R.rows() == y.size() && R.cols() == y.size());
  HP_.noalias() = H * P_;
  S_.noalias() = HP_ * H.transpose();
  S_ += R;
  ldlt_.compute(S_);
  if (ldlt_.info() != Eigen::Success || !ldlt_.isPositive()) return false;
  K_ = ldlt_.solve(HP_).transpose();  // K = P H^T S^-1 (P and S symmetric)
  x_ += K_ * (y - H * x_);
  IKH_ = -K_ * H;
  IKH_.diagonal().array() += 1.0;
  P_ = IKH_ * P_ * IKH_.transpose() + K_ * R * K_.transpose();
  IKH_ = 0.5 * (P_ + P_.transpose());
  P_ = IKH_;
  return true;
}

}  // namespace rpc::estimation
