#include "rpc/wbc/joint_task.hpp"

#include "rpc/wbc/actuation.hpp"

namespace rpc::wbc {

JointTask::JointTask(const RobotSystem& robot, std::string name)
    : SelectedJointTask(robot, std::move(name), Actuation(robot.model()).actuated_joints()) {}

}  // namespace rpc::wbc
