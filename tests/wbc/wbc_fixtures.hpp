// Test / benchmark fixtures: robots in standing postures and the TCIContainers a
// controller would build for them (task names as the TaskGainHandler uses them).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

#include "rpc/model/kinematics.hpp"
#include "rpc/model/robot_system.hpp"
#include "rpc/wbc/cam_task.hpp"
#include "rpc/wbc/com_task.hpp"
#include "rpc/wbc/joint_task.hpp"
#include "rpc/wbc/link_ori_task.hpp"
#include "rpc/wbc/link_pos_task.hpp"
#include "rpc/wbc/point_contact.hpp"
#include "rpc/wbc/rolling_joint_constraint.hpp"
#include "rpc/wbc/surface_contact.hpp"
#include "rpc/wbc/tci_container.hpp"

namespace rpc::wbc::test {

inline std::string urdf_path(const std::string& robot) {
  return std::string(RPC_SOURCE_DIR) + "/config/robots/" + robot + "/" + robot + ".urdf";
}

inline std::unique_ptr<rpc::model::RobotSystem> load_robot(const std::string& robot,
                                                           bool floating) {
  using rpc::model::BaseType;
  return std::make_unique<rpc::model::RobotSystem>(rpc::model::Model::from_urdf(
      urdf_path(robot), floating ? BaseType::kFloating : BaseType::kFixed));
}

inline void set_joint(const rpc::model::RobotSystem& rs, Eigen::VectorXd& q,
                      const std::string& name, double x) {
  q(rs.model().joints()[rs.model().joint_index(name)].idx_q) = x;
}

/// Knees bent by 2*bend (proximal = distal = bend), flat feet, soles at z = 0.
inline Eigen::VectorXd humanoid_standing_q(rpc::model::RobotSystem& rs, double bend = 0.4) {
  Eigen::VectorXd q = rpc::model::neutral_configuration(rs.model());
  for (const std::string s : {"l_", "r_"}) {
    set_joint(rs, q, s + "hip_pitch", -bend);
    set_joint(rs, q, s + "knee_proximal", bend);
    set_joint(rs, q, s + "knee_distal", bend);
    set_joint(rs, q, s + "ankle_pitch", -bend);
  }
  set_joint(rs, q, "l_shoulder_roll", 0.2);
  set_joint(rs, q, "r_shoulder_roll", -0.2);
  set_joint(rs, q, "l_elbow", -0.5);
  set_joint(rs, q, "r_elbow", -0.5);
  rs.update(q, Eigen::VectorXd::Zero(rs.nv()));
  q(2) -= rs.frame_pose(rs.tracked_index("l_foot_contact")).p.z();
  return q;
}

/// Trunk level, feet on the ground (z = 0).
inline Eigen::VectorXd quadruped_standing_q(rpc::model::RobotSystem& rs) {
  Eigen::VectorXd q = rpc::model::neutral_configuration(rs.model());
  for (const std::string s : {"fl_", "fr_", "hl_", "hr_"}) {
    set_joint(rs, q, s + "hip_flex", 0.8);
    set_joint(rs, q, s + "knee", -1.6);
  }
  rs.update(q, Eigen::VectorXd::Zero(rs.nv()));
  q(2) -= rs.frame_pose(rs.tracked_index("fl_foot")).p.z();
  return q;
}

/// Updates the robot at (q, v) and sets every task's desired position to its
/// current one.
inline void hold_current(TCIContainer& tci, rpc::model::RobotSystem& rs, const Eigen::VectorXd& q,
                         const Eigen::VectorXd& v) {
  rs.update(q, v);
  tci.update_all(rs, q, v);
  for (const auto& t : tci.tasks()) t->set_desired_pos(t->pos());
  tci.update_all(rs, q, v);
}

/// Humanoid: com, torso_ori, l/r_foot_pos, l/r_foot_ori, cam, joint; two sole
/// contacts l_foot / r_foot (16 x 8 cm); rolling-knee constraints.
inline void build_humanoid_tci(const rpc::model::RobotSystem& rs, TCIContainer& tci) {
  auto& com = tci.emplace_task<CoMTask>(rs, "com");
  com.set_kp(100.0);
  com.set_kd(20.0);
  com.set_weight(100.0);
  auto& torso = tci.emplace_task<LinkOriTask>(rs, "torso_ori", "torso");
  torso.set_kp(100.0);
  torso.set_kd(20.0);
  torso.set_weight(50.0);
  for (const std::string s : {"l", "r"}) {
    auto& p = tci.emplace_task<LinkPosTask>(rs, s + "_foot_pos", s + "_foot_contact");
    p.set_kp(200.0);
    p.set_kd(30.0);
    p.set_weight(10.0);
    auto& o = tci.emplace_task<LinkOriTask>(rs, s + "_foot_ori", s + "_foot_contact");
    o.set_kp(200.0);
    o.set_kd(30.0);
    o.set_weight(10.0);
  }
  auto& cam = tci.emplace_task<CAMTask>(rs, "cam");
  cam.set_kd(5.0);
  cam.set_weight(1.0);
  auto& joint = tci.emplace_task<JointTask>(rs, "joint");
  joint.set_kp(50.0);
  joint.set_kd(5.0);
  joint.set_weight(1.0);
  tci.emplace_contact<SurfaceContact>(rs, "l_foot", "l_foot_contact", 0.5, 0.08, 0.04, 800.0);
  tci.emplace_contact<SurfaceContact>(rs, "r_foot", "r_foot_contact", 0.5, 0.08, 0.04, 800.0);
  tci.emplace_internal_constraint<RollingJointConstraint>(rs, "l_knee_rolling", "l_knee_proximal",
                                                          "l_knee_distal");
  tci.emplace_internal_constraint<RollingJointConstraint>(rs, "r_knee_rolling", "r_knee_proximal",
                                                          "r_knee_distal");
}

/// Quadruped: com, body_ori (trunk), joint; four point feet.
inline void build_quadruped_tci(const rpc::model::RobotSystem& rs, TCIContainer& tci) {
  auto& com = tci.emplace_task<CoMTask>(rs, "com");
  com.set_kp(100.0);
  com.set_kd(20.0);
  com.set_weight(100.0);
  auto& ori = tci.emplace_task<LinkOriTask>(rs, "body_ori", "trunk");
  ori.set_kp(100.0);
  ori.set_kd(20.0);
  ori.set_weight(100.0);
  auto& joint = tci.emplace_task<JointTask>(rs, "joint");
  joint.set_kp(20.0);
  joint.set_kd(2.0);
  joint.set_weight(0.1);
  for (const std::string f : {"fl", "fr", "hl", "hr"}) {
    tci.emplace_contact<PointContact>(rs, f + "_foot", f + "_foot", 0.6, 150.0);
  }
}

}  // namespace rpc::wbc::test
