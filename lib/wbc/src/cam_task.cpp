#include "rpc/wbc/cam_task.hpp"

#include "rpc/wbc/centroidal_bias.hpp"

namespace rpc::wbc {

CAMTask::CAMTask(const RobotSystem& robot, std::string name)
    : Task(std::move(name), 3, 0, robot.nv()) {}

void CAMTask::compute(const RobotSystem& robot, const VecRef& /*q*/, const VecRef& v) {
  J_ = robot.centroidal_matrix().bottomRows<3>();
  Jdot_v_ = centroidal_momentum_bias(robot).tail<3>();
  vel_.noalias() = J_ * v;
  // pos_err_ stays zero: a momentum task has no position.
}

}  // namespace rpc::wbc
