#include "rpc/wbc/com_task.hpp"

#include "rpc/wbc/centroidal_bias.hpp"

namespace rpc::wbc {

CoMTask::CoMTask(const RobotSystem& robot, std::string name, Axes axes)
    : Task(std::move(name), axes == Axes::kXY ? 2 : 3, axes == Axes::kXY ? 2 : 3, robot.nv()) {}

void CoMTask::compute(const RobotSystem& robot, const VecRef& /*q*/, const VecRef& v) {
  const int d = dim();
  const double m = robot.data().mass;
  J_ = robot.com_jacobian().topRows(d);
  Jdot_v_ = centroidal_momentum_bias(robot).head(d) / m;
  pos_ = robot.com().head(d);
  pos_err_ = pos_des_ - pos_;
  vel_.noalias() = J_ * v;
}

}  // namespace rpc::wbc
