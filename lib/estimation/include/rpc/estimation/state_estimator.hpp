// StateEstimator: SensorData (+ GroundTruth in cheater mode) -> RobotState, one call per tick.
//
// Pipeline of update():
//   1. InputValidator: bad size / NaN / Inf / stale samples are rejected (counted in
//      rejected(), `out` untouched, nothing to publish); an exact repeat of the last
//      tick returns kRepeat (re-publish the previous STATE, see input_validator.hpp).
//   2. LegKinematics: orientation R_WB and w_W from the IMU (cheater: ground truth),
//      foot positions/velocities relative to the base, ground normal forces, CoM
//      relative to the base.
//   3. ContactDetector: force hysteresis (or the schedule set through contacts()).
//      Cheater mode uses GROUND_TRUTH foot_contact instead.
//   4. Base position/velocity: SimpleEstimator, KfEstimator or ground truth.
//   5. STATE: base pose and WORLD twist, q/qd copied, contacts, com = p + c_rel,
//      com_vel = v + cdot_rel, dcm = com + com_vel / omega with
//      omega = sqrt(gravity / com_height_nominal), utime/seq of the SENSORS sample,
//      `estimator` kind and the rejected count. A non-finite result is never written:
//      the sample counts as rejected and the filter re-initialises on the next one.
// dt = utime difference to the previous accepted sample (servo_dt for the first),
// clamped to [1e-5, 0.05] s.
// Sizes: `out` must be prepared once by init_state() (the only allocating call
// besides the constructor, which loads the URDF).
// Real-time safety: update() and update_cheater() do not allocate.
#pragma once

#include <memory>

#include "rpc/estimation/contact_detector.hpp"
#include "rpc/estimation/estimator_config.hpp"
#include "rpc/estimation/input_validator.hpp"
#include "rpc/estimation/kf_estimator.hpp"
#include "rpc/estimation/leg_kinematics.hpp"
#include "rpc/estimation/simple_estimator.hpp"
#include "rpc/interface/ground_truth.hpp"
#include "rpc/interface/robot_state.hpp"
#include "rpc/interface/sensor_data.hpp"
#include "rpc/model/model.hpp"

namespace rpc::estimation {

enum class UpdateResult { kPublished, kRejected, kRepeat };

class StateEstimator {
 public:
  /// Loads cfg.urdf (floating base). Throws rpc::config::ConfigError "<file>: <key>: ..."
  /// for an unreadable URDF (urdf) or unknown frames (imu_frame, foot_frames), and
  /// std::runtime_error if the IMU frame is not on the base link.
  explicit StateEstimator(const EstimatorConfig& cfg);

  /// Sizes a RobotState, SensorData and GroundTruth for this robot (allocates).
  void init_state(rpc::interface::RobotState& out) const;
  void init_sensors(rpc::interface::SensorData& s) const;
  void init_ground_truth(rpc::interface::GroundTruth& gt) const;
  /// Counts a sample the node refused before it reached update() (wrong counts in the message).
  void count_rejected(const char* why) { reject(why); }

  /// A restarted estimator: before the first update, continue from the base position and
  /// velocity of the last published state (world frame) rather than from the configured
  /// initial_base_xy at rest, so the state the controller sees does not jump. False (ignored)
  /// once the estimator has started.
  bool resume_at(const Eigen::Vector3d& base_pos, const Eigen::Vector3d& base_vel);

  /// Modes kf and simple.
  UpdateResult update(const rpc::interface::SensorData& s, rpc::interface::RobotState& out);
  /// Mode cheater (any mode may call it): ground truth base, contacts from `gt`;
  /// gt.seq must equal s.seq (else rejected).
  UpdateResult update_cheater(const rpc::interface::SensorData& s, const rpc::interface::GroundTruth& gt,
                              rpc::interface::RobotState& out);

  ContactDetector& contacts() { return contacts_; }
  const ContactDetector& contacts() const { return contacts_; }
  const EstimatorConfig& config() const { return cfg_; }
  const rpc::model::Model& model() const { return *model_; }
  const LegKinematics& kinematics() const { return kin_; }
  const SimpleEstimator& simple() const { return simple_; }
  const KfEstimator& kf() const { return kf_; }
  int num_joints() const { return kin_.num_joints(); }
  int num_feet() const { return static_cast<int>(cfg_.foot_frames.size()); }
  double omega() const { return omega_; }

  int64_t rejected() const { return rejected_; }
  InputVerdict last_verdict() const { return last_verdict_; }
  /// Why the last sample was rejected (static text), "" if it was not.
  const char* last_error() const { return last_error_; }

 private:
  UpdateResult screen(const rpc::interface::SensorData& s, double& dt);
  UpdateResult reject(const char* why);
  bool fill_state(const rpc::interface::SensorData& s, const Eigen::Vector3d& p_W, const Eigen::Vector3d& v_W,
                  rpc::interface::EstimatorKind kind, rpc::interface::RobotState& out) const;

  EstimatorConfig cfg_;
  std::shared_ptr<const rpc::model::Model> model_;
  LegKinematics kin_;
  ContactDetector contacts_;
  InputValidator validator_;
  SimpleEstimator simple_;
  KfEstimator kf_;
  double omega_;
  int64_t prev_utime_ = -1;
  int64_t rejected_ = 0;
  InputVerdict last_verdict_ = InputVerdict::kOk;
  const char* last_error_ = "";
};

}  // namespace rpc::estimation
