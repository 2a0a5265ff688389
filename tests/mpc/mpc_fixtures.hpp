// Test / benchmark fixtures of the MPC: the project's robots in a standing posture (from the
// URDF through rpc::model), their SRBD constants and MPC configurations.
#pragma once

#include <Eigen/Core>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "rpc/model/centroidal.hpp"
#include "rpc/model/kinematics.hpp"
#include "rpc/model/robot_system.hpp"
#include "rpc/mpc/mpc_config.hpp"

namespace rpc::mpc::test {

struct RobotFixture {
  std::unique_ptr<rpc::model::RobotSystem> rs;
  Eigen::VectorXd q;  ///< standing configuration, soles / feet at z = 0
  double mass = 0.0;
  Eigen::Matrix3d body_inertia;        ///< about the CoM, base axes (base is level)
  Eigen::Vector3d com;                 ///< world
  std::vector<std::string> feet;       ///< contact frames
  std::vector<Eigen::Vector3d> foot;   ///< world positions at q
  std::vector<Eigen::Vector3d> hip_B;  ///< foot position minus CoM, base axes, z dropped
};

inline RobotFixture make_robot(const std::string& robot, const std::vector<std::string>& feet,
                               const std::map<std::string, double>& posture) {
  RobotFixture f;
  const std::string urdf =
      std::string(RPC_SOURCE_DIR) + "/config/robots/" + robot + "/" + robot + ".urdf";
  f.rs = std::make_unique<rpc::model::RobotSystem>(
      rpc::model::Model::from_urdf(urdf, rpc::model::BaseType::kFloating));
  const rpc::model::Model& model = f.rs->model();
  f.q = rpc::model::neutral_configuration(model);
  for (const auto& [joint, value] : posture)
    f.q(model.joints()[model.joint_index(joint)].idx_q) = value;
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(model.nv());
  f.rs->update(f.q, v);
  f.q(2) -= f.rs->frame_pose(f.rs->tracked_index(feet.front())).p.z();
  f.rs->update(f.q, v);
  f.mass = f.rs->data().mass;
  f.body_inertia = f.rs->centroidal_inertia().bottomRightCorner<3, 3>();
  f.com = f.rs->com();
  f.feet = feet;
  for (const std::string& name : feet) {
    const Eigen::Vector3d p = f.rs->frame_pose(f.rs->tracked_index(name)).p;
    f.foot.push_back(p);
    f.hip_B.push_back(Eigen::Vector3d(p.x() - f.com.x(), p.y() - f.com.y(), 0.0));
  }
  return f;
}

inline RobotFixture quadruped() {
  std::map<std::string, double> posture;
  for (const std::string leg : {"fl_", "fr_", "hl_", "hr_"}) {
    posture[leg + "hip_flex"] = 0.8;
    posture[leg + "knee"] = -1.6;
  }
  return make_robot("quadruped", {"fl_foot", "fr_foot", "hl_foot", "hr_foot"}, posture);
}

inline std::map<std::string, double> humanoid_posture(double shoulder_roll) {
  std::map<std::string, double> posture;
  for (const std::string s : {"l_", "r_"}) {
    posture[s + "hip_pitch"] = -0.4;
    posture[s + "knee_proximal"] = 0.4;
    posture[s + "knee_distal"] = 0.4;
    posture[s + "ankle_pitch"] = -0.4;
    posture[s + "elbow"] = -0.5;
  }
  posture["l_shoulder_roll"] = shoulder_roll;
  posture["r_shoulder_roll"] = -shoulder_roll;
  return posture;
}

inline RobotFixture humanoid() {
  return make_robot("humanoid", {"l_foot_contact", "r_foot_contact"}, humanoid_posture(0.2));
}

/// Weights after Di Carlo et al. (Theta, p, omega, v), inputs 1e-5 / N^2.
inline MpcConfig quadruped_mpc_config(const RobotFixture& f) {
  MpcConfig c;
  c.horizon = 10;
  c.dt = 0.03;
  c.mass = f.mass;
  c.body_inertia = f.body_inertia;
  for (const std::string& name : f.feet) {
    ContactSpec s;
    s.name = name;
    s.type = ContactType::Point;
    s.mu = 0.6;
    s.fz_max = 150.0;
    c.contacts.push_back(s);
  }
  c.state_weight << 2.5, 2.5, 10, 2, 2, 50, 0.1, 0.1, 0.3, 2, 2, 1;
  c.input_weight << 1e-5, 1e-5, 1e-5, 1e-5, 1e-5, 1e-5;
  return c;
}

inline MpcConfig humanoid_mpc_config(const RobotFixture& f) {
  MpcConfig c;
  c.horizon = 10;
  c.dt = 0.05;
  c.mass = f.mass;
  c.body_inertia = f.body_inertia;
  for (const std::string& name : f.feet) {
    ContactSpec s;
    s.name = name;
    s.type = ContactType::Surface;
    s.mu = 0.6;
    s.fz_max = 800.0;
    s.half_length = 0.08;
    s.half_width = 0.04;
    c.contacts.push_back(s);
  }
  c.state_weight << 20, 20, 20, 10, 10, 50, 1, 1, 1, 2, 2, 2;
  c.input_weight << 1e-5, 1e-5, 1e-5, 1e-5, 1e-5, 1e-5;
  return c;
}

}  // namespace rpc::mpc::test
