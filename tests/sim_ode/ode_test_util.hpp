// Shared helpers of the ODE backend tests: robot specs and postures.
#pragma once

#include <Eigen/Core>
#include <string>

#include "rpc/model/data.hpp"
#include "rpc/model/dynamics.hpp"
#include "rpc/model/kinematics.hpp"
#include "rpc/model/model.hpp"
#include "rpc/sim/ode_backend.hpp"

namespace rpc::sim::test {

inline std::string robot_urdf(const std::string& robot) {
  return std::string(RPC_SOURCE_DIR) + "/config/robots/" + robot + "/" + robot + ".urdf";
}

inline SimRobotSpec humanoid_spec() {
  SimRobotSpec s;
  s.urdf_path = robot_urdf("humanoid");
  s.floating_base = true;
  s.foot_frames = {"l_foot_contact", "r_foot_contact"};
  s.imu_frame = "imu";
  s.coupled = {{"l_knee_proximal", "l_knee_distal"}, {"r_knee_proximal", "r_knee_distal"}};
  return s;
}

inline SimRobotSpec quadruped_spec() {
  SimRobotSpec s;
  s.urdf_path = robot_urdf("quadruped");
  s.floating_base = true;
  s.foot_frames = {"fl_foot", "fr_foot", "hl_foot", "hr_foot"};
  s.imu_frame = "imu";
  return s;
}

inline SimRobotSpec arm_spec() {
  SimRobotSpec s;
  s.urdf_path = robot_urdf("arm");
  s.floating_base = false;
  s.imu_frame = "";
  return s;
}

/// Joint vector (backend order) with the named joints set, others 0.
inline Eigen::VectorXd joints(const PhysicsBackend& b,
                              std::initializer_list<std::pair<const char*, double>> set) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(b.num_joints());
  for (const auto& [name, value] : set) {
    for (int j = 0; j < b.num_joints(); ++j) {
      if (b.joint_names()[j] == name) q[j] = value;
    }
  }
  return q;
}

/// Humanoid crouched standing posture: knees 0.3 + 0.3, hips and ankles -0.3,
/// soles level with the pelvis; arms slightly away from the body.
inline Eigen::VectorXd humanoid_stand(const PhysicsBackend& b) {
  return joints(b, {{"l_hip_pitch", -0.3},
                    {"r_hip_pitch", -0.3},
                    {"l_knee_proximal", 0.3},
                    {"r_knee_proximal", 0.3},
                    {"l_knee_distal", 0.3},
                    {"r_knee_distal", 0.3},
                    {"l_ankle_pitch", -0.3},
                    {"r_ankle_pitch", -0.3},
                    {"l_shoulder_roll", 0.2},
                    {"r_shoulder_roll", -0.2},
                    {"l_elbow", -0.3},
                    {"r_elbow", -0.3}});
}

/// Base height that puts the lowest of `frames` at height `z` for posture q
/// (identity base orientation), from the model's forward kinematics.
inline double base_height_for(const OdeBackend& b, const Eigen::VectorXd& q,
                              const std::vector<std::string>& frames, double z) {
  const rpc::model::Model& m = b.model();
  rpc::model::Data d(m);
  Eigen::VectorXd qm = rpc::model::neutral_configuration(m);
  for (int j = 0; j < b.num_joints(); ++j) qm[m.joints()[j].idx_q] = q[j];
  qm.head<3>().setZero();
  rpc::model::forward_kinematics(m, d, qm);
  double lowest = 1e9;
  for (const auto& f : frames) lowest = std::min(lowest, d.X_WF[m.frame_index(f)].p.z());
  return z - lowest;
}

/// Model configuration (nq) for a backend state (floating base first).
inline Eigen::VectorXd model_q(const OdeBackend& b, const BaseState& base,
                               const Eigen::VectorXd& q) {
  const rpc::model::Model& m = b.model();
  Eigen::VectorXd qm = rpc::model::neutral_configuration(m);
  if (m.floating_base()) {
    qm.head<3>() = base.pos_W;
    qm.segment<4>(3) << base.quat_WB.w(), base.quat_WB.x(), base.quat_WB.y(), base.quat_WB.z();
  }
  for (int j = 0; j < b.num_joints(); ++j) qm[m.joints()[j].idx_q] = q[j];
  return qm;
}

/// Joint PD gains bounded by each joint's locked inertia I_j = M(q)_jj so the
/// explicit PD stays far inside its stability limit at the backend's timestep
/// (kp dt^2 / I <= 0.49 against the limit 4, kd dt / I <= 0.5 against 2):
///   kp_j = min(kp_max, (0.7 / dt)^2 I_j),  kd_j = min(kd_max, 0.5 I_j / dt).
inline void bounded_pd_gains(const OdeBackend& b, const BaseState& base, const Eigen::VectorXd& q,
                             double kp_max, double kd_max, Eigen::VectorXd& kp,
                             Eigen::VectorXd& kd) {
  const rpc::model::Model& m = b.model();
  rpc::model::Data d(m);
  const Eigen::MatrixXd& M = rpc::model::crba(m, d, model_q(b, base, q));
  const double dt = b.timestep();
  kp.resize(b.num_joints());
  kd.resize(b.num_joints());
  for (int j = 0; j < b.num_joints(); ++j) {
    const double I = M(m.joints()[j].idx_v, m.joints()[j].idx_v);
    kp[j] = std::min(kp_max, (0.7 / dt) * (0.7 / dt) * I);
    kd[j] = std::min(kd_max, 0.5 * I / dt);
  }
}

}  // namespace rpc::sim::test
