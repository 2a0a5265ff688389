// SelectedJointTask: joint-space task on a named subset of the joints.
//
//   x = q_j (rad or m) for the selected joints j (in the order given),
//   J = selection rows of the identity (d x nv), Jdot_v = 0,
//   pos_err = q_des - q_j, vel = v_j.
// pos_dim = dim = number of joints. Throws std::runtime_error at construction
// for an unknown joint name or an empty list.
#pragma once

#include <string>
#include <vector>

#include "rpc/wbc/task.hpp"

namespace rpc::wbc {

class SelectedJointTask : public Task {
 public:
  SelectedJointTask(const RobotSystem& robot, std::string name,
                    const std::vector<std::string>& joint_names);

  /// q index and v index of each selected joint.
  const std::vector<int>& q_indices() const { return idx_q_; }
  const std::vector<int>& v_indices() const { return idx_v_; }

 protected:
  /// For JointTask: selection given by model joint indices.
  SelectedJointTask(const RobotSystem& robot, std::string name, const std::vector<int>& joints);
  void compute(const RobotSystem& robot, const VecRef& q, const VecRef& v) override;

 private:
  std::vector<int> idx_q_, idx_v_;
};

}  // namespace rpc::wbc
