#include "rpc/estimation/kf_estimator.hpp"

#include <algorithm>
#include <stdexcept>

namespace rpc::estimation {

namespace {

int checked_feet(int num_feet) {
  if (num_feet < 1 || num_feet > kMaxFeet)
    throw std::invalid_argument("KfEstimator: num_feet not in [1, 4]");
  return num_feet;
}

}  // namespace

// Per-axis layout: state [p, v, p_F1 .. p_Fn]; measurements [r_1 .. r_n, -rdot_1 .. -rdot_n].
KfEstimator::KfEstimator(const EstimatorConfig& cfg, int num_feet)
    : cfg_(cfg.kf),
      base_xy0_(cfg.initial_base_xy),
      foot_ground_height_(cfg.foot_ground_height),
      nf_(checked_feet(num_feet)),
      n_(2 + nf_),
      nm_(2 * nf_),
      kf_{KalmanFilter(n_), KalmanFilter(n_), KalmanFilter(n_)} {
  A_.setIdentity(n_, n_);
  b_.setZero(n_);
  Q_.setZero(n_, n_);
  H_.setZero(nm_, n_);
  for (int i = 0; i < nf_; ++i) {
    H_(i, 0) = -1.0;
    H_(i, 2 + i) = 1.0;
    H_(nf_ + i, 1) = 1.0;
  }
  y_.setZero(nm_);
  R_.setZero(nm_, nm_);
}

Eigen::Vector3d KfEstimator::axis_state(int index) const {
  return {kf_[0].x()[index], kf_[1].x()[index], kf_[2].x()[index]};
}

void KfEstimator::initialize(const LegMeasurement& m, const ContactDetector& contacts) {
  const Eigen::Vector3d p0 = initial_base_position(m, contacts, base_xy0_, foot_ground_height_);
  KfMatrix P0 = KfMatrix::Zero(n_, n_);
  P0.diagonal().setConstant(cfg_.init_pos_std * cfg_.init_pos_std);
  P0(1, 1) = cfg_.init_vel_std * cfg_.init_vel_std;
  for (int a = 0; a < 3; ++a) {
    KfVector x0 = KfVector::Zero(n_);
    x0[0] = p0[a];
    x0[1] = v0_[a];
    for (int i = 0; i < nf_; ++i) x0[2 + i] = p0[a] + m.r_W[static_cast<std::size_t>(i)][a];
    kf_[static_cast<std::size_t>(a)].reset(x0, P0);
  }
  init_ = true;
}

void KfEstimator::build_process(const ContactDetector& contacts, double dt) {
  A_(0, 1) = dt;
  const double sa2 = cfg_.accel_std * cfg_.accel_std;
  Q_(0, 0) = sa2 * 0.25 * dt * dt * dt * dt;
  Q_(0, 1) = Q_(1, 0) = sa2 * 0.5 * dt * dt * dt;
  Q_(1, 1) = sa2 * dt * dt;
  for (int i = 0; i < nf_; ++i) {
    const double s = contacts.contact(i) ? cfg_.foot_stance_std : cfg_.foot_swing_std;
    Q_(2 + i, 2 + i) = s * s * dt;
  }
}

void KfEstimator::build_noise(const ContactDetector& contacts) {
  for (int i = 0; i < nf_; ++i) {
    const double f = contacts.contact(i) ? 1.0 : cfg_.swing_meas_factor;
    R_(i, i) = f * f * cfg_.kin_pos_std * cfg_.kin_pos_std;
    R_(nf_ + i, nf_ + i) = f * f * cfg_.kin_vel_std * cfg_.kin_vel_std;
  }
}

void KfEstimator::update(const LegMeasurement& m, const ContactDetector& contacts, double dt) {
  if (!init_) {
    initialize(m, contacts);
    return;
  }
  build_process(contacts, dt);
  build_noise(contacts);
  for (int a = 0; a < 3; ++a) {
    b_[0] = 0.5 * dt * dt * m.accel_W[a];
    b_[1] = dt * m.accel_W[a];
    for (int i = 0; i < nf_; ++i) {
      y_[i] = m.r_W[static_cast<std::size_t>(i)][a];
      y_[nf_ + i] = -m.rdot_W[static_cast<std::size_t>(i)][a];
    }
    KalmanFilter& kf = kf_[static_cast<std::size_t>(a)];
    kf.predict(A_, b_, Q_);
    kf.update(H_, y_, R_);
  }
}

}  // namespace rpc::estimation
