// RobotDescription: what every process must agree on about one robot, loaded once from
// config/robots/<robot>/robot.yaml (the one robot file; process configs name it with
// `robot: <robot>` or a path and keep only their own parameters).
//
//   name: humanoid
//   urdf: humanoid.urdf              # relative to this file (or absolute)
//   base: floating                   # floating | fixed
//   servo_dt: 0.001                  # [s] the servo period of every process
//   imu_frame: imu                   # URDF frame of the IMU (fixed base: may be the root link)
//   torso_frame: torso               # optional: the frame the torso tasks / teleop "torso" use
//   feet:                            # THE foot order: SENSORS foot_wrench, STATE contacts, WBC
//     - {name: l_foot, frame: l_foot_contact, side: left, type: surface, half_length: 0.08,
//        half_width: 0.04}           # surface: a rectangular sole (frame at its centre)
//     - {name: fl_foot, frame: fl_foot, type: point, ground_height: 0.02}
//                                    # point: a sphere whose centre is the frame, ground_height =
//                                    # its radius (the frame's height when touching the ground)
//   couplings:                       # passive joints driven by another: q = ratio q_master + offset,
//     - {joint: l_knee_proximal, master: l_knee_distal}        # beyond the URDF's <mimic>s (a
//                                    # rolling knee: ratio 1, offset 0, which URDF cannot state)
//   nominal_posture: {l_hip_pitch: -0.35}   # the standing posture (others 0); also the sim's
//                                    # initial posture
//   com_height: 0.69                 # [m] CoM height over the soles in the nominal stance: the
//                                    # LIPM / DCM height of the controller, planner and estimator
//   joint_limits:                    # optional overrides of the URDF (tighter, never wider)
//     l_knee_distal: {q: [0.0, 1.2], velocity: 15, effort: 150}
//   safety:                          # the bridge policy's numbers (rpc::bridge::BridgePolicy), the
//     command_timeout: 0.05          # same for the simulator and the hardware bridge [s robot]
//     hold_time: 0.0                 # [s robot] hold the last command after the timeout
//     gain_ramp_time: 0.2            # [s robot] damping -> command gain ramp
//     shutdown_damping_time: 0.3     # [s] on stop (SIGTERM, the supervisor gone): damping ticks
//                                    # first, then the device stops (hardware: exit motor mode)
//     damping_kd: 3.0                # [N m s/rad], or {default: 3.0, l_wrist_yaw: 0.5}
//
// Loading checks every name against the URDF (through rpc::model) and every number's range;
// errors read "<robot.yaml>: <key>: <what>". Gravity is the model's (rpc::model::Model::gravity).
// Not real-time (start-up only).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "rpc/model/joint_coupling.hpp"

#include "rpc/config/config.hpp"
#include "rpc/model/model.hpp"

namespace rpc::robot {

enum class FootType { kSurface, kPoint };
enum class Side { kNone, kLeft, kRight };

struct FootSpec {
  std::string name;
  std::string frame;
  Side side = Side::kNone;
  FootType type = FootType::kSurface;
  double half_length = 0.0;    ///< surface: sole half size along the frame's x [m]
  double half_width = 0.0;     ///< surface: along y [m]
  double ground_height = 0.0;  ///< height of the frame above the ground in contact [m]
};

struct SafetySpec {
  double command_timeout = 0.05;
  double hold_time = 0.0;
  double gain_ramp_time = 0.2;
  double shutdown_damping_time = 0.3;  ///< [s] damping ticks before a bridge stops its device
  Eigen::VectorXd damping_kd;  ///< per joint
};

struct RobotDescription {
  std::string name;
  std::string file;  ///< the robot.yaml it came from
  std::string urdf;  ///< resolved path
  bool floating_base = true;
  double servo_dt = 0.001;
  std::string imu_frame;
  std::string torso_frame;
  std::vector<FootSpec> feet;
  /// Every coupling of the robot: the URDF's <mimic>s, then robot.yaml's `couplings`
  /// (rpc::model::merge_couplings). Simulators enforce them, the WBC constrains them, the hardware
  /// bridge reads a coupled joint from its master's motor.
  std::vector<rpc::model::JointCoupling> couplings;
  double com_height = 0.0;
  SafetySpec safety;

  // Derived from the URDF and the overrides (rpc::model joint order, every 1-DoF joint).
  std::shared_ptr<const rpc::model::Model> model;
  std::vector<std::string> joint_names;
  Eigen::VectorXd nominal_q;     ///< nominal posture per joint [rad | m]
  Eigen::VectorXd q_min, q_max;  ///< position limits (continuous joints: -inf, +inf)
  Eigen::VectorXd qd_max;        ///< velocity limits (0: none given)
  Eigen::VectorXd effort_max;    ///< effort limits (0: a passive joint)

  int num_joints() const { return static_cast<int>(joint_names.size()); }
  int num_feet() const { return static_cast<int>(feet.size()); }
  std::vector<std::string> foot_frames() const;
  /// Index of a foot by name, or -1.
  int foot_index(const std::string& name) const;
  /// |g| of the model [m/s^2].
  double gravity() const { return model->gravity().norm(); }
  /// LIPM natural frequency sqrt(g / com_height) [1/s].
  double omega() const;
};

/// Where the robot file of `robot` is: a path to a .yaml as it is, otherwise
/// config/robots/<robot>/robot.yaml (relative to the working directory, then to RPC_SOURCE_DIR).
std::string robot_file(const std::string& robot);

/// Loads and validates. Throws rpc::config::ConfigError "<file>: <key>: <what>".
RobotDescription load_robot(const std::string& robot);

/// The robot a process config names under `key`; a missing or unreadable robot file is reported
/// at that key of the process config ("config/controller/humanoid.yaml: robot: ...").
RobotDescription load_robot_of(const rpc::config::Config& process_cfg, const std::string& key = "robot");

}  // namespace rpc::robot
