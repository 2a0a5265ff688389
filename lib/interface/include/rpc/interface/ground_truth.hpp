// GroundTruth: what the simulator knows exactly for one tick (on the wire: GROUND_TRUTH,
// rpc::ground_truth_t): base pose and world twist, whole-body CoM, foot contacts and the net
// ground force on each foot in the world, ground contacts of non-foot bodies (a fall).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

namespace rpc::interface {

struct GroundTruth {
  int64_t utime = 0;
  int64_t seq = 0;
  Eigen::Vector3d base_pos_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond base_quat_WB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d base_lin_vel_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d base_ang_vel_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_vel_W = Eigen::Vector3d::Zero();
  std::vector<uint8_t> foot_contact;
  Eigen::Matrix3Xd foot_force_W;
  int num_other_contacts = 0;

  void resize(int num_feet) {
    foot_contact.assign(static_cast<std::size_t>(num_feet), 0);
    foot_force_W.setZero(3, num_feet);
  }
  int num_feet() const { return static_cast<int>(foot_contact.size()); }
};

}  // namespace rpc::interface
