// RobotState: the estimated state of one servo tick (on the wire: STATE, rpc::state_t).
// Base: pose of the URDF root link origin in the world, linear and angular velocity in WORLD
// axes; joints in rpc::model order; foot contacts in the robot file's foot order; CoM, its
// velocity and the DCM xi = c + cdot / omega in the world. utime / seq of the SENSORS sample.
// to_generalized(): the robot model's q / v (floating base: [p, quat(w x y z), joints] and
// [v_W, w_B, joint rates], the model's convention), see docs/robot_model.md.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

namespace rpc::interface {

enum class EstimatorKind : int8_t { kCheater = 0, kSimple = 1, kKf = 2 };

struct RobotState {
  int64_t utime = 0;
  int64_t seq = 0;
  Eigen::Vector3d base_pos_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond base_quat_WB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d base_lin_vel_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d base_ang_vel_W = Eigen::Vector3d::Zero();
  Eigen::VectorXd q, qd;
  std::vector<uint8_t> foot_contact;
  Eigen::Vector3d com_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_vel_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d dcm_W = Eigen::Vector3d::Zero();
  EstimatorKind estimator = EstimatorKind::kKf;
  int32_t rejected_inputs = 0;

  void resize(int num_joints, int num_feet) {
    q.setZero(num_joints);
    qd.setZero(num_joints);
    foot_contact.assign(static_cast<std::size_t>(num_feet), 0);
  }
  int num_joints() const { return static_cast<int>(q.size()); }
  int num_feet() const { return static_cast<int>(foot_contact.size()); }

  /// Fills the model's generalized q (nq) and v (nv). Returns false (q, v partly written) when
  /// a number is not finite or the base quaternion is not unit within 1e-3.
  bool to_generalized(bool floating_base, Eigen::VectorXd& q_out, Eigen::VectorXd& v_out) const;
};

}  // namespace rpc::interface
