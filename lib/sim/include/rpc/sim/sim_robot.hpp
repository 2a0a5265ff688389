// SimRobot: a robot in a physics engine, as a bridge device or the motor emulator uses it (no
// LCM): the backend chosen by config, the initial posture on the ground, the joint impedance
// evaluated at every physics substep, scheduled external wrenches (pushes), the optional virtual
// fixture, sensor noise, and the readings of SENSORS and GROUND_TRUTH.
//
// Config (config/sim/<robot>_<engine>.yaml; the robot file gives the URDF, base, feet, IMU,
// couplings, servo_dt and the initial joint posture = its nominal posture):
//   robot: humanoid
//   engine: mujoco                 # mujoco | ode
//   physics_substeps: 1            # physics dt = servo_dt / substeps
//   foot_contact_threshold: 5.0    # [N] normal force for the GROUND_TRUTH contact flag
//   ground_friction: 1.0
//   joint_damping: 0.0             # passive viscous damping [N m s/rad]
//   joint_armature: 0.0            # reflected rotor inertia [kg m^2]
//   initial: {base_xy: [0, 0], base_yaw: 0, base_height: auto, joints: {l_hip_pitch: -0.4}}
//                                  # base_height auto: the lowest foot frame at its ground height
//                                  # (over the terrain's height at base_xy);
//                                  # joints: overrides of the nominal posture
//   fixture: {enabled: false, kp: 5000, kd: 500, release_after: 0}   # virtual base fixture
//   noise: {seed: 1, gyro_std: 0, gyro_bias: [0,0,0], accel_std: 0, accel_bias: [0,0,0],
//           joint_pos_std: 0, joint_vel_std: 0}
//   payload: {link: r_hand, mass: 2.0, offset: [0, 0, -0.05], half_size: 0.03}
//                                  # a solid cube welded to `link` (offset in the link frame), in
//                                  # the simulated robot only: the controllers' model does not
//                                  # know it (an unmodelled load); no collision geometry
//   terrain: {profile: [[1.0, 0], [1.8, 0.07]], width: 3}   # static ground boxes in both engines
//                                  # (a height profile along x: ramps, plateaus, steps; terrain.hpp)
//   bridge: {...}                  # the bridge section (rpc::bridge, not read here)
//
// Stepping: step(targets, utime) runs `substeps` physics steps from the state at robot time
// `utime`; at each one tau = tau_ff + kp (q_des - q) + kd (qd_des - qd) on the current joint
// state, clamped to the effort limits (passive joints: 0). Pushes are active for robot times in
// [start, start + duration). The fixture releases itself at release_after (robot time, if > 0).
// Real-time safety: step(), read(), read_truth() do not allocate.
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <random>
#include <string>

#include "rpc/config/config.hpp"
#include "rpc/interface/ground_truth.hpp"
#include "rpc/interface/joint_targets.hpp"
#include "rpc/interface/sensor_data.hpp"
#include "rpc/robot/robot_description.hpp"
#include "rpc/sim/physics_backend.hpp"

namespace rpc::sim {

struct NoiseConfig {
  unsigned seed = 1;
  double gyro_std = 0.0, accel_std = 0.0, joint_pos_std = 0.0, joint_vel_std = 0.0;
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();
  bool any() const {
    return gyro_std > 0 || accel_std > 0 || joint_pos_std > 0 || joint_vel_std > 0 || !gyro_bias.isZero() ||
           !accel_bias.isZero();
  }
};

struct FixtureConfig {
  bool enabled = false;
  double kp = 5000.0, kd = 500.0;  ///< linear [N/m], [N s/m]; rotational uses kp/10, kd/10
  double release_after = 0.0;      ///< [s robot], 0: only on operator command
};

struct PayloadConfig {
  std::string link;  ///< empty: no payload
  double mass = 0.0;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  double half_size = 0.03;
};

/// The robot's URDF text with the payload added (a link rpc_payload on a fixed joint to
/// payload.link, a solid cube's inertia). Throws std::runtime_error when the link does not exist.
std::string urdf_with_payload(const std::string& urdf_text, const PayloadConfig& payload);

struct SimConfig {
  std::string file;
  std::string engine;
  int substeps = 1;
  double foot_contact_threshold = 5.0;
  SimRobotSpec spec;
  Eigen::Vector2d base_xy = Eigen::Vector2d::Zero();
  double base_yaw = 0.0;
  bool base_height_auto = true;
  double base_height = 0.0;
  double sole_clearance = 0.0;  ///< height of the lowest foot frame (the robot's foot ground height)
  Eigen::VectorXd initial_q;    ///< per joint (rpc::model order)
  Eigen::VectorXd effort_limit;
  FixtureConfig fixture;
  NoiseConfig noise;
  PayloadConfig payload;
  TerrainProfile terrain;  ///< empty: flat ground (spec.terrain holds its boxes)
};

/// Reads the keys above from `c` (a sim config that also holds `bridge:`). Throws ConfigError.
SimConfig load_sim_config(const rpc::config::Config& c, const rpc::robot::RobotDescription& robot);

/// A push: an external wrench on a body (world frame, at its link origin) over robot time
/// [start_utime, start_utime + duration).
struct Push {
  std::string body;
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero(), torque_W = Eigen::Vector3d::Zero();
  int64_t start_utime = 0;
  double duration = 0.0;
};

class SimRobot {
 public:
  /// Builds the backend and places the robot in its initial posture. Throws (ConfigError for the
  /// engine, std::runtime_error from the backend naming the URDF).
  explicit SimRobot(const SimConfig& cfg);

  PhysicsBackend& backend() { return *backend_; }
  const PhysicsBackend& backend() const { return *backend_; }
  const SimConfig& config() const { return cfg_; }
  int num_joints() const { return backend_->num_joints(); }
  int num_feet() const { return static_cast<int>(cfg_.spec.foot_frames.size()); }

  void step(const rpc::interface::JointTargets& targets, int64_t utime);
  /// SENSORS content of the current state (utime, seq, bridge_mode untouched).
  void read(rpc::interface::SensorData& out);
  /// GROUND_TRUTH content of the current state (utime, seq untouched).
  void read_truth(rpc::interface::GroundTruth& out);

  /// Schedules a push (up to kMaxPushes at a time; the oldest is replaced). False with `error`
  /// for an unknown body or a non-finite number.
  bool push(const Push& p, std::string* error);
  void release_fixture() { fixture_active_ = false; }
  bool fixture_active() const { return fixture_active_; }

  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& qd() const { return qd_; }
  const Eigen::VectorXd& applied_tau() const { return tau_; }
  const BaseState& initial_base() const { return base0_; }

  static constexpr int kMaxPushes = 8;

 private:
  struct ActivePush {
    int body = -1;
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
    int64_t start = 0, end = 0;
  };
  void compute_initial_state(const rpc::model::Model& model);
  void apply_external_wrenches(int64_t utime);

  SimConfig cfg_;
  std::unique_ptr<PhysicsBackend> backend_;
  BaseState base0_;
  Eigen::VectorXd q0_;
  bool fixture_active_ = false;
  int root_body_ = -1;
  std::array<ActivePush, kMaxPushes> pushes_{};
  struct Wrench {
    int body = -1;
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
  };
  std::array<Wrench, kMaxPushes + 1> wrenches_{}, last_wrenches_{};  ///< per body, this / last step
  int num_wrenches_ = 0, num_last_wrenches_ = 0;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Eigen::VectorXd q_, qd_, tau_;
  std::vector<FootReading> feet_;
};

}  // namespace rpc::sim
