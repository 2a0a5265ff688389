#include "rpc/wbc/link_ori_task.hpp"

#include "rpc/wbc/rotation_error.hpp"

namespace rpc::wbc {

LinkOriTask::LinkOriTask(const RobotSystem& robot, std::string name, const std::string& frame)
    : Task(std::move(name), 3, 4, robot.nv()), frame_(robot.tracked_index(frame)) {
  pos_des_ << 1.0, 0.0, 0.0, 0.0;
}

void LinkOriTask::compute(const RobotSystem& robot, const VecRef& /*q*/, const VecRef& v) {
  J_ = robot.frame_jacobian(frame_).bottomRows<3>();
  Jdot_v_ = robot.frame_jdot_v(frame_).tail<3>();
  const Eigen::Quaterniond q_WF(robot.frame_pose(frame_).R);
  pos_ = wxyz_from_quat(q_WF);
  pos_err_ = orientation_error_W(quat_from_wxyz(pos_des_.head<4>()), q_WF);
  vel_.noalias() = J_ * v;
}

}  // namespace rpc::wbc
