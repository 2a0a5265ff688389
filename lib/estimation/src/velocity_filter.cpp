#include "rpc/estimation/velocity_filter.hpp"

#include <cmath>
#include <stdexcept>

namespace rpc::estimation {

VelocityFilter::VelocityFilter(const SimpleConfig& cfg)
    : type_(cfg.filter), cutoff_hz_(cfg.cutoff_hz), window_(cfg.window) {
  if (!(cutoff_hz_ > 0.0)) throw std::invalid_argument("VelocityFilter: cutoff_hz must be > 0");
  if (window_ < 1 || window_ > kMaxWindow)
    throw std::invalid_argument("VelocityFilter: window not in [1, 256]");
}

const Eigen::Vector3d& VelocityFilter::update(const Eigen::Vector3d& x, double dt) {
  if (type_ == VelocityFilterType::kLowPass) {
    if (!init_) {
      y_ = x;
      init_ = true;
      return y_;
    }
    const double a = dt / (dt + 1.0 / (2.0 * M_PI * cutoff_hz_));
    y_ += a * (x - y_);
    return y_;
  }
  if (filled_ == window_) {
    sum_ -= ring_[static_cast<std::size_t>(next_)];
  } else {
    ++filled_;
  }
  ring_[static_cast<std::size_t>(next_)] = x;
  sum_ += x;
  next_ = (next_ + 1) % window_;
  if (next_ == 0) {  // once per window: drop the rounding the running sum accumulated
    sum_.setZero();
    for (int j = 0; j < filled_; ++j) sum_ += ring_[static_cast<std::size_t>(j)];
  }
  y_ = sum_ / static_cast<double>(filled_);
  init_ = true;
  return y_;
}

void VelocityFilter::reset() {
  init_ = false;
  y_.setZero();
  sum_.setZero();
  next_ = 0;
  filled_ = 0;
}

}  // namespace rpc::estimation
