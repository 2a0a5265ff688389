// sim_bridge configuration (config/sim/*.yaml), validated at start-up.
//
//   robot: humanoid
//   urdf: config/robots/humanoid/humanoid.urdf
//   floating_base: true
//   engine: mujoco                 # mujoco | ode
//   mode: lockstep                 # lockstep | realtime
//   servo_dt: 0.001                # [s] SENSORS period
//   physics_substeps: 1            # physics dt = servo_dt / substeps
//   lockstep_timeout: 1.0          # [s wall] wait for JOINT_COMMAND(k), then step anyway
//   command_timeout: 0.05          # [s robot] older command -> damping
//   damping_kd: 2.0                # [N m s/rad]
//   foot_frames: [l_foot_contact, r_foot_contact]
//   foot_contact_threshold: 5.0    # [N] normal force for the GROUND_TRUTH contact flag
//   imu_frame: imu
//   coupled_joints: [[l_knee_proximal, l_knee_distal], [r_knee_proximal, r_knee_distal]]
//   ground_friction: 1.0
//   joint_damping: 0.0             # passive viscous damping [N m s/rad]
//   joint_armature: 0.0            # [kg m^2]
//   initial:
//     base_xy: [0, 0]
//     base_yaw: 0
//     base_height: auto            # auto: lowest sole at z = sole_clearance
//     sole_clearance: 0.0          # [m] (point feet: the foot radius)
//     joints: {l_hip_pitch: -0.4}  # others 0
//   fixture: {enabled: false, kp: 5000, kd: 500, release_after: 0}  # virtual base fixture
//   noise: {seed: 1, gyro_std: 0, gyro_bias: [0,0,0], accel_std: 0, accel_bias: [0,0,0],
//           joint_pos_std: 0, joint_vel_std: 0}
#pragma once

#include <map>
#include <string>

#include "rpc/config/config.hpp"
#include "rpc/sim/physics_backend.hpp"

namespace rpc::sim_bridge {

using rpc::sim::BaseState;
using rpc::sim::FootReading;
using rpc::sim::ImuReading;
using rpc::sim::PhysicsBackend;
using rpc::sim::SimRobotSpec;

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
  double kp = 5000.0, kd = 500.0;     ///< linear [N/m], [N s/m]; rotational uses kp/10, kd/10
  double release_after = 0.0;         ///< [s robot], 0: only on operator command
};

struct SimConfig {
  std::string file;
  std::string robot;
  std::string engine;
  bool lockstep = true;
  double servo_dt = 0.001;
  int substeps = 1;
  double lockstep_timeout_s = 1.0;
  double command_timeout_s = 0.05;
  double damping_kd = 2.0;
  double foot_contact_threshold = 5.0;
  SimRobotSpec spec;
  // initial state
  Eigen::Vector2d base_xy = Eigen::Vector2d::Zero();
  double base_yaw = 0.0;
  bool base_height_auto = true;
  double base_height = 0.0;
  double sole_clearance = 0.0;
  std::map<std::string, double> initial_joints;
  FixtureConfig fixture;
  NoiseConfig noise;
};

/// Throws rpc::config::ConfigError ("<file>: <key>: ...") on any problem.
SimConfig load_sim_config(const std::string& path);

}  // namespace rpc::sim_bridge
