// Test / benchmark fixtures of the MPC: the project's robots in a standing posture (from the
// URDF through rpc::model), their SRBD constants and MPC configurations.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "rpc/model/centroidal.hpp"
#include "rpc/model/kinematics.hpp"
#include "rpc/model/robot_system.hpp"
#include "rpc/mpc/locomotion_mpc.hpp"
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

/// N = 10 steps of dt, one contact per foot of the fixture made from `prototype`.
inline MpcConfig mpc_config(const RobotFixture& f, double dt, const ContactSpec& prototype) {
  MpcConfig c;
  c.horizon = 10;
  c.dt = dt;
  c.mass = f.mass;
  c.body_inertia = f.body_inertia;
  for (const std::string& name : f.feet) {
    c.contacts.push_back(prototype);
    c.contacts.back().name = name;
  }
  c.input_weight.setConstant(1e-5);  // [1/N^2], [1/(N m)^2]
  return c;
}

inline ContactSpec contact_spec(ContactType type, double mu, double fz_max,
                                double half_length = 0.08, double half_width = 0.04) {
  ContactSpec s;
  s.type = type;
  s.mu = mu;
  s.fz_max = fz_max;
  s.half_length = half_length;
  s.half_width = half_width;
  return s;
}

/// Point feet, mu 0.6, 150 N; weights after Di Carlo et al. (Theta, p, omega, v).
inline MpcConfig quadruped_mpc_config(const RobotFixture& f) {
  MpcConfig c = mpc_config(f, 0.03, contact_spec(ContactType::Point, 0.6, 150.0));
  c.state_weight << 2.5, 2.5, 10, 2, 2, 50, 0.1, 0.1, 0.3, 2, 2, 1;
  return c;
}

/// 16 x 8 cm soles, mu 0.6, 800 N.
inline MpcConfig humanoid_mpc_config(const RobotFixture& f) {
  MpcConfig c = mpc_config(f, 0.05, contact_spec(ContactType::Surface, 0.6, 800.0, 0.08, 0.04));
  c.state_weight << 20, 20, 20, 10, 10, 50, 1, 1, 1, 2, 2, 2;
  return c;
}

inline LocomotionMpcConfig quadruped_locomotion_config(const RobotFixture& f) {
  LocomotionMpcConfig c;
  c.mpc = quadruped_mpc_config(f);
  c.height = f.com.z();
  c.hip_H = f.hip_B;
  c.foot_placement.height = f.com.z();
  return c;
}

/// Nominal footholds beside the CoM (a biped's CoM passes over its stance foot), capture-
/// point feedback instead of the Raibert gain.
inline LocomotionMpcConfig humanoid_locomotion_config(const RobotFixture& f) {
  LocomotionMpcConfig c;
  c.mpc = humanoid_mpc_config(f);
  c.height = f.com.z();
  for (const Eigen::Vector3d& h : f.hip_B) c.hip_H.emplace_back(0.0, h.y(), 0.0);
  c.foot_placement.height = f.com.z();
  c.foot_placement.k_velocity = 0.0;
  c.foot_placement.k_capture = 0.5;
  c.foot_placement.max_reach = 0.25;
  return c;
}

/// The VI-MPC manoeuvre's arms: both shoulders roll out from 0.2 to 1.5 rad and back
/// (1.2 s period) from t = 0.5 s; the other joints stay in the standing posture.
struct ArmSwing {
  explicit ArmSwing(const RobotFixture& f, bool swing = true)
      : nj(f.rs->model().nq() - 7),
        l_roll(f.rs->model().joints()[f.rs->model().joint_index("l_shoulder_roll")].idx_q - 7),
        r_roll(f.rs->model().joints()[f.rs->model().joint_index("r_shoulder_roll")].idx_q - 7),
        q0(f.q.tail(nj)),
        swinging(swing) {}
  double shoulder(double t) const {
    if (t < 0.5 || !swinging) return 0.2;
    return 0.2 + 0.65 * (1.0 - std::cos(2.0 * M_PI * (t - 0.5) / 1.2));
  }
  Eigen::VectorXd joints(double t) const {
    Eigen::VectorXd q = q0;
    q(l_roll) = shoulder(t);
    q(r_roll) = -shoulder(t);
    return q;
  }
  /// Predicted joints of steps k = 0..N from t (column k at t + k dt).
  void plan(double t, double dt, Eigen::MatrixXd& out) const {
    for (int k = 0; k < out.cols(); ++k) out.col(k) = joints(t + k * dt);
  }
  int nj, l_roll, r_roll;
  Eigen::VectorXd q0;
  bool swinging;
};

}  // namespace rpc::mpc::test
