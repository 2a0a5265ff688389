#include "rpc/wbc/link_pos_task.hpp"

namespace rpc::wbc {

LinkPosTask::LinkPosTask(const RobotSystem& robot, std::string name, const std::string& frame)
    : Task(std::move(name), 3, 3, robot.nv()), frame_(robot.tracked_index(frame)) {}

void LinkPosTask::compute(const RobotSystem& robot, const VecRef& /*q*/, const VecRef& v) {
  J_ = robot.frame_jacobian(frame_).topRows<3>();
  Jdot_v_ = robot.frame_jdot_v(frame_).head<3>();
  pos_ = robot.frame_pose(frame_).p;
  pos_err_ = pos_des_ - pos_;
  vel_.noalias() = J_ * v;
}

}  // namespace rpc::wbc
