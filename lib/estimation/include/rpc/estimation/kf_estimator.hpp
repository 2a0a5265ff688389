// Linear Kalman filter over base position, base velocity and foot positions
// (after Bloesch et al. 2013, with the orientation taken from the IMU so that the
// filter is linear).
//
// State (world frame), n = 6 + 3 nf:  x = [p_WB (3), v_WB (3), p_WF_1 (3) ... p_WF_nf (3)]
// Process (dt from the SENSORS utime difference, a_W = IMU acceleration in world
// with gravity removed, see leg_kinematics.hpp):
//   p <- p + v dt + a_W dt^2 / 2,   v <- v + a_W dt,   p_F,i <- p_F,i
//   Q = accel_std^2 G G^T (x) I3 on (p, v) with G = [dt^2/2, dt] (white acceleration),
//       foot_std_i^2 dt I3 on p_F,i,  foot_std_i = foot_stance_std (contact) or
//       foot_swing_std (released: the foot may move freely).
// Measurements (LegMeasurement, world axes), for every foot i:
//   r_i       = p_F,i - p            (leg kinematics: R_WB fk_i(q)),  std kin_pos_std
//   -rdot_i   = v                    (a stance foot does not slide),   std kin_vel_std
//   both stds are multiplied by swing_meas_factor for a foot not in contact.
// Initialisation at the first sample: p = initial_base_position(), v = 0,
// p_F,i = p + r_i, P = diag(init_pos_std^2 I3, init_vel_std^2 I3, init_pos_std^2 ...).
// Implementation: A, Q, H, R and P0 are all of the form M (x) I3 (the axes never mix), so
// the 3-D filter is exactly three independent filters, one per world axis, with state
// [p_a, v_a, p_F1,a ... p_Fn,a] (2 + nf) and 2 nf measurements: ~10x cheaper than the
// (6 + 3 nf)-state filter and identical to it (test_kalman_filter checks this against the
// full 3-D filter run by the generic KalmanFilter).
// Real-time safety: update() does not allocate (KalmanFilter fixed-max sizes).
#pragma once

#include <Eigen/Core>
#include <array>

#include "rpc/estimation/contact_detector.hpp"
#include "rpc/estimation/estimator_config.hpp"
#include "rpc/estimation/kalman_filter.hpp"
#include "rpc/estimation/leg_kinematics.hpp"

namespace rpc::estimation {

class KfEstimator {
 public:
  /// Throws std::invalid_argument for a foot count outside [1, kMaxFeet].
  KfEstimator(const EstimatorConfig& cfg, int num_feet);

  void update(const LegMeasurement& m, const ContactDetector& contacts, double dt);
  void reset() { init_ = false; }
  /// Before the first update: start at the base's horizontal position `p` and velocity `v`
  /// (a restarted estimator resuming from the last state on the bus) instead of the configured
  /// initial_base_xy at rest; the height still comes from the stance feet.
  void resume_at(const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
    base_xy0_ = p.head<2>();
    v0_ = v;
  }

  bool initialized() const { return init_; }
  Eigen::Vector3d position() const { return axis_state(0); }
  Eigen::Vector3d velocity() const { return axis_state(1); }
  Eigen::Vector3d foot_position(int i) const { return axis_state(2 + i); }
  /// Filter of world axis a (0 x, 1 y, 2 z).
  const KalmanFilter& axis_filter(int a) const { return kf_[static_cast<std::size_t>(a)]; }

 private:
  Eigen::Vector3d axis_state(int index) const;
  void initialize(const LegMeasurement& m, const ContactDetector& contacts);
  void build_process(const ContactDetector& contacts, double dt);
  void build_noise(const ContactDetector& contacts);

  KfConfig cfg_;
  Eigen::Vector2d base_xy0_;
  Eigen::Vector3d v0_ = Eigen::Vector3d::Zero();
  double foot_ground_height_;
  int nf_;
  int n_;
  int nm_;
  bool init_ = false;
  std::array<KalmanFilter, 3> kf_;
  KfMatrix A_;
  KfVector b_;
  KfMatrix Q_;
  KfObsMatrix H_;
  KfMeasVector y_;
  KfMeasMatrix R_;
};

}  // namespace rpc::estimation
