#include "rpc/estimation/simple_estimator.hpp"

namespace rpc::estimation {

SimpleEstimator::SimpleEstimator(const EstimatorConfig& cfg)
    : base_xy0_(cfg.initial_base_xy),
      foot_ground_height_(cfg.foot_ground_height),
      filter_(cfg.simple) {}

void SimpleEstimator::reset() {
  init_ = false;
  filter_.reset();
}

void SimpleEstimator::update(const LegMeasurement& m, const ContactDetector& contacts, double dt) {
  if (!init_) {
    p_W_ = initial_base_position(m, contacts, base_xy0_, foot_ground_height_);
    for (int i = 0; i < m.num_feet; ++i)
      anchor_[static_cast<std::size_t>(i)] = p_W_ + m.r_W[static_cast<std::size_t>(i)];
    v_raw_.setZero();
    filter_.update(v_raw_, dt);
    init_ = true;
    return;
  }
  const Eigen::Vector3d p_pred = p_W_ + filter_.value() * dt;
  Eigen::Vector3d p_sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (int i = 0; i < m.num_feet; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (!contacts.contact(i)) continue;
    if (contacts.touchdown(i)) anchor_[k] = p_pred + m.r_W[k];
    p_sum += anchor_[k] - m.r_W[k];
    v_sum -= m.rdot_W[k];
    ++n;
  }
  if (n == 0) {  // flight: hold the velocity, integrate the position
    v_raw_ = filter_.value();
    p_W_ = p_pred;
    return;
  }
  p_W_ = p_sum / n;
  v_raw_ = v_sum / n;
  filter_.update(v_raw_, dt);
}

}  // namespace rpc::estimation
