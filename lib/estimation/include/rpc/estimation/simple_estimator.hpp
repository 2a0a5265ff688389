// Simple base estimator: leg kinematics with stance-foot anchors.
//
// Orientation and angular velocity come from the IMU (LegKinematics). For every
// foot in contact an anchor a_i (world position of the foot) is latched on the
// touchdown tick from the current estimate, and is then held fixed while the
// foot stays in contact:
//   a_i           = p_WB,pred + r_i            (on touchdown; p_WB,pred = p + v dt)
//   p_WB          = mean_{i in stance} (a_i - r_i)
//   v_raw         = mean_{i in stance} (-rdot_i)      (stance feet do not move)
//   v_WB          = VelocityFilter(v_raw)             (low-pass or moving average)
// With no foot in contact the velocity is held and the position integrated:
// p_WB += v_WB dt. The first sample initialises p_WB (initial_base_position).
// Inputs: world-frame LegMeasurement (see leg_kinematics.hpp), the contact
// detector's decision for this tick, dt [s] since the previous sample.
// Real-time safety: update() does not allocate.
#pragma once

#include <Eigen/Core>
#include <array>

#include "rpc/estimation/contact_detector.hpp"
#include "rpc/estimation/estimator_config.hpp"
#include "rpc/estimation/leg_kinematics.hpp"
#include "rpc/estimation/velocity_filter.hpp"

namespace rpc::estimation {

class SimpleEstimator {
 public:
  explicit SimpleEstimator(const EstimatorConfig& cfg);

  void update(const LegMeasurement& m, const ContactDetector& contacts, double dt);
  void reset();
  /// Before the first update: start at the base's horizontal position `p` (see KfEstimator).
  void resume_at(const Eigen::Vector3d& p) { base_xy0_ = p.head<2>(); }

  bool initialized() const { return init_; }
  const Eigen::Vector3d& position() const { return p_W_; }
  const Eigen::Vector3d& velocity() const { return filter_.value(); }
  /// Raw (unfiltered) kinematic velocity of the last update.
  const Eigen::Vector3d& raw_velocity() const { return v_raw_; }
  const Eigen::Vector3d& anchor(int i) const { return anchor_[static_cast<std::size_t>(i)]; }

 private:
  Eigen::Vector2d base_xy0_;
  double foot_ground_height_;
  VelocityFilter filter_;
  bool init_ = false;
  Eigen::Vector3d p_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_raw_ = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, kMaxFeet> anchor_{};
};

}  // namespace rpc::estimation
