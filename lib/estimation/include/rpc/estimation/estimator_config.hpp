// Typed configuration of the estimator (config/estimator/<robot>.yaml).
//
//   robot: humanoid               # the robot file (config/robots/<robot>/robot.yaml) gives the
//                                 # URDF, IMU frame, feet (order = SENSORS foot_wrench order,
//                                 # type, ground height), servo_dt (dt of the first tick),
//                                 # gravity (the model's) and com_height (DCM: omega = sqrt(g/z))
//   mode: kf                      # kf | simple | cheater
//   initial_base_xy: [0, 0]       # [m] base x, y at the first sample (z from the stance feet)
//   contact:
//     force_on: 80                # [N] normal force above which a foot touches down
//     force_off: 30               # [N] below which a foot in contact lifts off (< force_on)
//     source: force               # force | schedule (LOCOMOTION_PLAN phases, biped only)
//   simple:
//     velocity_filter: lowpass    # lowpass (first order, cutoff_hz) | moving_average (window)
//     cutoff_hz: 30               # [Hz]
//     window: 20                  # [samples], 1..kMaxWindow
//   kf:                           # standard deviations, see docs/estimator.md
//     accel_std: 1.0              # [m/s^2] white acceleration noise of the IMU input
//     foot_stance_std: 0.002      # [m/sqrt(s)] random walk of a foot in contact
//     foot_swing_std: 2.0         # [m/sqrt(s)] random walk of a released foot
//     kin_pos_std: 0.003          # [m] leg-kinematics position measurement
//     kin_vel_std: 0.05           # [m/s] stance-foot velocity pseudo-measurement
//     swing_meas_factor: 1000     # measurement std multiplier for a foot not in contact
//     init_pos_std: 0.01          # [m]
//     init_vel_std: 0.1           # [m/s]
//
// load_estimator_config() validates everything at start-up and throws
// rpc::config::ConfigError "<file>: <key>: <what>" (unknown keys included).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace rpc::model {
class Model;
}

namespace rpc::estimation {

/// Upper bound on the number of feet (sizes the allocation-free workspaces).
constexpr int kMaxFeet = 4;

enum class EstimatorMode { kCheater, kSimple, kKf };
enum class FootType { kSurface, kPoint };
enum class ContactSource { kForce, kSchedule };
enum class VelocityFilterType { kLowPass, kMovingAverage };

struct ContactConfig {
  double force_on = 80.0;   ///< [N] touchdown threshold on the world-vertical ground force
  double force_off = 30.0;  ///< [N] lift-off threshold, < force_on (hysteresis)
  ContactSource source = ContactSource::kForce;
};

struct SimpleConfig {
  VelocityFilterType filter = VelocityFilterType::kLowPass;
  double cutoff_hz = 30.0;
  int window = 20;
};

struct KfConfig {
  double accel_std = 1.0;
  double foot_stance_std = 0.002;
  double foot_swing_std = 2.0;
  double kin_pos_std = 0.003;
  double kin_vel_std = 0.05;
  double swing_meas_factor = 1000.0;
  double init_pos_std = 0.01;
  double init_vel_std = 0.1;
};

struct EstimatorConfig {
  std::string file;  ///< the YAML it came from (for messages)
  std::shared_ptr<const rpc::model::Model> model;  ///< the robot's (else loaded from urdf)
  EstimatorMode mode = EstimatorMode::kKf;
  std::string urdf;
  std::string imu_frame = "imu";
  std::vector<std::string> foot_frames;
  FootType foot_type = FootType::kSurface;
  double foot_ground_height = 0.0;
  Eigen::Vector2d initial_base_xy = Eigen::Vector2d::Zero();
  double servo_dt = 0.001;
  double gravity = 9.81;
  double com_height_nominal = 0.75;
  ContactConfig contact;
  SimpleConfig simple;
  KfConfig kf;
};

/// Loads and validates `path` (relative paths of `urdf` are used as written:
/// processes run from the repository root). Throws ConfigError naming file:key.
EstimatorConfig load_estimator_config(const std::string& path);

/// Same from YAML text; `name` stands for the file in error messages.
EstimatorConfig parse_estimator_config(const std::string& yaml, const std::string& name);

const char* to_string(EstimatorMode mode);

}  // namespace rpc::estimation
