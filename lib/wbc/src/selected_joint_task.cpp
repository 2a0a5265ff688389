#include "rpc/wbc/selected_joint_task.hpp"

#include <stdexcept>

namespace rpc::wbc {

namespace {
std::vector<int> joint_indices(const RobotSystem& robot, const std::vector<std::string>& names) {
  std::vector<int> out;
  for (const auto& n : names) out.push_back(robot.model().joint_index(n));
  return out;
}
int checked_size(const std::vector<int>& joints, const std::string& name) {
  if (joints.empty())
    throw std::runtime_error("rpc::wbc::SelectedJointTask '" + name + "': no joints");
  return static_cast<int>(joints.size());
}
}  // namespace

SelectedJointTask::SelectedJointTask(const RobotSystem& robot, std::string name,
                                     const std::vector<std::string>& joint_names)
    : SelectedJointTask(robot, std::move(name), joint_indices(robot, joint_names)) {}

SelectedJointTask::SelectedJointTask(const RobotSystem& robot, std::string name,
                                     const std::vector<int>& joints)
    : Task(name, checked_size(joints, name), static_cast<int>(joints.size()), robot.nv()) {
  const auto& mj = robot.model().joints();
  for (int k = 0; k < static_cast<int>(joints.size()); ++k) {
    idx_q_.push_back(mj[joints[k]].idx_q);
    idx_v_.push_back(mj[joints[k]].idx_v);
    J_(k, mj[joints[k]].idx_v) = 1.0;
  }
}

void SelectedJointTask::compute(const RobotSystem& /*robot*/, const VecRef& q, const VecRef& v) {
  for (int k = 0; k < dim(); ++k) {
    pos_(k) = q(idx_q_[k]);
    vel_(k) = v(idx_v_[k]);
  }
  pos_err_ = pos_des_ - pos_;
  // J_ is constant (set in the constructor); Jdot_v_ stays zero.
}

}  // namespace rpc::wbc
