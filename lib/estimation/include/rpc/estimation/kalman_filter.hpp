// Discrete linear Kalman filter with fixed maximum sizes (no heap allocation).
//
//   predict:  x <- A x + b                 P <- A P A^T + Q
//   update:   S = H P H^T + R,  K = P H^T S^-1
//             x <- x + K (y - H x)         P <- (I - K H) P (I - K H)^T + K R K^T  (Joseph form)
// b is the known input's effect (B u). All matrices are passed at their actual
// sizes: A, Q n x n; H m x n; R m x m; y m, with n = size() <= kMaxStates and
// m <= kMaxMeasurements. R must be symmetric positive definite, P stays symmetric
// (re-symmetrised after every step). Sizes are asserted, not thrown.
// Real-time safety: predict()/update() do not allocate (all Eigen objects have
// compile-time maximum sizes, so temporaries live on the stack).
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "rpc/estimation/estimator_config.hpp"

namespace rpc::estimation {

constexpr int kMaxStates = 6 + 3 * kMaxFeet;
constexpr int kMaxMeasurements = 6 * kMaxFeet;

using KfVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxStates, 1>;
using KfMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxStates, kMaxStates>;
using KfMeasVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxMeasurements, 1>;
using KfMeasMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxMeasurements, kMaxMeasurements>;
using KfObsMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxMeasurements, kMaxStates>;
using KfGainMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxStates, kMaxMeasurements>;

class KalmanFilter {
 public:
  /// Throws std::invalid_argument unless 1 <= num_states <= kMaxStates.
  explicit KalmanFilter(int num_states);

  /// Sets the state and its covariance (n and n x n).
  void reset(const KfVector& x0, const KfMatrix& P0);
  void predict(const KfMatrix& A, const KfVector& b, const KfMatrix& Q);
  /// Returns false (and leaves x, P unchanged) if S is not positive definite.
  bool update(const KfObsMatrix& H, const KfMeasVector& y, const KfMeasMatrix& R);

  int size() const { return n_; }
  const KfVector& x() const { return x_; }
  KfVector& x() { return x_; }
  const KfMatrix& P() const { return P_; }
  /// Gain of the last successful update (n x m).
  const KfGainMatrix& gain() const { return K_; }

 private:
  int n_;
  KfVector x_;
  KfMatrix P_;
  KfGainMatrix K_;
  KfMatrix IKH_;
  KfMeasMatrix S_;
  KfObsMatrix HP_;
  Eigen::LDLT<KfMeasMatrix> ldlt_;
};

}  // namespace rpc::estimation
