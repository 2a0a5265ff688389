// Controller configuration (config/controller/<robot>.yaml), validated at
// start-up; every error names the file and the key path.
//
//   robot: humanoid                   # the robot file gives the URDF, base, servo_dt, torso
//                                     # frame, nominal posture, com_height (StandUp/Balance CoM
//                                     # height; 0 = keep the current one), the rolling-knee
//                                     # couplings (internal constraints) and the feet
//   wbc: ihwbc                        # ihwbc | wbic
//   joint_gains: {kp: 40, kd: 2, overrides: {l_ankle_roll: {kp: 20, kd: 1}}}
//   contacts:                         # WBC contacts on the robot's feet (frame, type, sole size
//     - {foot: l_foot, mu: 0.6, max_fz: 600}   # from the robot file)
//   tasks:                             # list order = WBIC priority
//     - {name: com, type: com, kp: [..3], kd: [..3], weight: [..3]}
//     - {name: torso_ori, type: link_ori, frame: torso, kp: 100, kd: 20, weight: 10}
//     - {name: joint, type: joint, kp: 50, kd: 5, weight: 0.1}
//     - {name: neck, type: selected_joint, joints: [neck_pitch], ...}
//     - {name: cam, type: cam, kd: 1, weight: 0.01}
//   locomotion: {initialize_duration: 0.5, stand_up_duration: 1.0, sway_amplitude: [0, 0.03, 0],
//                sway_frequency: 0.4, contact_ramp_duration: 0.2}
//   manipulation:
//     hands: [{name: r_hand, pos_task: r_hand_pos, ori_task: r_hand_ori, reference: torso,
//              duration: 2.0}]
//     gripper_joint: finger_joint     # optional; gripper-open/close move it (joint task)
//     gripper_open: 0.04
//     gripper_closed: 0.0
//     postures:                       # optional; operator `posture-<name>` (manipulation Posture):
//       arms_out: {duration: 0.6, joints: {l_shoulder_roll: 1.5, r_shoulder_roll: -1.5}}
//                                     # these joints' targets move there (min-jerk, duration [s]),
//                                     # the hands' tasks are off until the next hand target
//   ihwbc: {lambda_qddot: 1e-6, lambda_rf: 1e-6, w_contact: 1e3, torque_limits: false,
//           integrator: {vel_cutoff_hz: 2, pos_cutoff_hz: 1, max_pos_err: 0.2}}
//   wbic: {w_floating: 1.0, w_rf: 1e-6}
//   walking: {feet: [...], swing_height: 0.05, ...}   # optional, see walking_config.hpp
//   mpc: {feet: [...], horizon: 10, dt: 0.03, gait: trot, ...}   # optional, mpc_locomotion_config.hpp
#pragma once

#include <Eigen/Core>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "rpc/model/joint_coupling.hpp"
#include "rpc/controller/mpc_locomotion_config.hpp"
#include "rpc/controller/walking_config.hpp"
#include "rpc/wbc/ihwbc.hpp"
#include "rpc/wbc/wbic.hpp"

namespace rpc::model {
class Model;
}

namespace rpc::controller {

struct TaskSpec {
  std::string name, type, frame;
  std::vector<std::string> joints;
  Eigen::VectorXd kp, kd, weight;  ///< size 1 (broadcast) or the task dimension
};

struct ContactSpec {
  std::string name, type, frame;
  double mu = 0.6, half_length = 0.08, half_width = 0.04, max_fz = 500.0;
};

struct HandSpec {
  std::string name, pos_task, ori_task, reference = "world";
  double duration = 2.0;
  double ki = 0.0;           ///< integral gain of the hand position [1/s^3] (0: none)
  double ki_max_acc = 10.0;  ///< anti-windup: |ki I| <= this per axis [m/s^2]
};

struct PostureSpec {
  std::string name;
  double duration = 1.0;
  std::vector<std::pair<std::string, double>> joints;  ///< actuated joint -> target [rad or m]
};

struct ControllerConfig {
  std::string file, robot, urdf, wbc = "ihwbc", torso_frame;
  std::shared_ptr<const rpc::model::Model> model;  ///< the robot file's (else loaded from urdf)
  double gravity = 9.81;                           ///< |g| of the model [m/s^2]
  bool floating_base = true;
  double servo_dt = 0.001;
  double joint_kp = 0.0, joint_kd = 0.0;
  std::map<std::string, std::pair<double, double>> joint_gain_overrides;
  std::map<std::string, double> nominal_posture;
  double com_height = 0.0;
  std::vector<rpc::model::JointCoupling> couplings;  ///< the robot's (URDF <mimic> + robot.yaml)
  std::vector<ContactSpec> contacts;
  std::vector<TaskSpec> tasks;
  // locomotion
  double initialize_duration = 0.5, stand_up_duration = 1.0, contact_ramp_duration = 0.2;
  Eigen::Vector3d sway_amplitude = Eigen::Vector3d(0.0, 0.03, 0.0);
  double sway_frequency = 0.4;
  // manipulation
  std::vector<HandSpec> hands;
  std::string gripper_joint;
  double gripper_open = 0.0, gripper_closed = 0.0;
  std::vector<PostureSpec> postures;
  WalkingConfig walking;  ///< `walking:` (walking_config.hpp); empty feet: no walking
  MpcLocomotionConfig mpc;  ///< `mpc:` (mpc_locomotion_config.hpp); empty feet: no MPC locomotion
  rpc::wbc::IhwbcConfig ihwbc;
  rpc::wbc::WbicConfig wbic;
};

/// Loads and validates. Paths (urdf) are taken as written (relative to the
/// working directory, the repo root for processes started by the supervisor).
ControllerConfig load_controller_config(const std::string& path);

}  // namespace rpc::controller
