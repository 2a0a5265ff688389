#include "rpc/wbc/wbo_task.hpp"

#include "rpc/wbc/centroidal_bias.hpp"
#include "rpc/wbc/rotation_error.hpp"

namespace rpc::wbc {

WBOTask::WBOTask(const RobotSystem& robot, const std::string& proxy_frame, std::string name)
    : Task(std::move(name), 3, 4, robot.nv()), frame_(robot.tracked_index(proxy_frame)) {
  pos_des_ << 1.0, 0.0, 0.0, 0.0;
}

void WBOTask::compute(const RobotSystem& robot, const VecRef& /*q*/, const VecRef& v) {
  const Eigen::Matrix3d I_c = robot.centroidal_inertia().bottomRightCorner<3, 3>();
  const Eigen::LLT<Eigen::Matrix3d> llt(I_c);
  J_ = llt.solve(robot.centroidal_matrix().bottomRows<3>());
  vel_.noalias() = J_ * v;
  const Eigen::Vector3d w_avg = vel_;
  const Eigen::Vector3d kdot_bias = centroidal_momentum_bias(robot).tail<3>();
  Jdot_v_ = llt.solve(kdot_bias - centroidal_inertia_rate(robot) * w_avg);
  const Eigen::Quaterniond q_WP(robot.frame_pose(frame_).R);
  pos_ = wxyz_from_quat(q_WP);
  pos_err_ = orientation_error_W(quat_from_wxyz(pos_des_.head<4>()), q_WP);
}

}  // namespace rpc::wbc
