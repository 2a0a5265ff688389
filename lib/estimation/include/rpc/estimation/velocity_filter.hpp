// 3-D velocity filter of the simple estimator.
//
//   lowpass (first order, cutoff f_c [Hz]):  y_k = y_{k-1} + a (x_k - y_{k-1}),
//       a = dt / (dt + 1 / (2 pi f_c))   (exact-enough discretisation of 1/(tau s + 1))
//   moving_average (window N samples):        y_k = (1/n) sum_{j=k-n+1..k} x_j, n = min(k, N)
// The first sample after construction or reset() initialises the output.
// Group delay: low-pass ~ 1/(2 pi f_c); moving average (N - 1) dt / 2.
// Real-time safety: no allocation (the window lives in a fixed array).
#pragma once

#include <Eigen/Core>
#include <array>

#include "rpc/estimation/estimator_config.hpp"

namespace rpc::estimation {

class VelocityFilter {
 public:
  static constexpr int kMaxWindow = 256;

  /// Throws std::invalid_argument for cutoff <= 0 or a window outside [1, kMaxWindow].
  explicit VelocityFilter(const SimpleConfig& cfg);

  /// Filters one sample taken `dt` [s] after the previous one; returns the output.
  const Eigen::Vector3d& update(const Eigen::Vector3d& x, double dt);
  const Eigen::Vector3d& value() const { return y_; }
  void reset();

 private:
  VelocityFilterType type_;
  double cutoff_hz_;
  int window_;
  bool init_ = false;
  Eigen::Vector3d y_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_ = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, kMaxWindow> ring_{};
  int next_ = 0;
  int filled_ = 0;
};

}  // namespace rpc::estimation
