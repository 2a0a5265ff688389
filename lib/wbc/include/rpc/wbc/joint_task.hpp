// JointTask: joint-space posture task on every ACTUATED joint (model joint order,
// passive joints such as the proximal rolling knee excluded; see Actuation).
// Same maps as SelectedJointTask: x = q_a, J = S_a (na x nv), Jdot_v = 0.
// Default name "joint".
#pragma once

#include "rpc/wbc/selected_joint_task.hpp"

namespace rpc::wbc {

class JointTask : public SelectedJointTask {
 public:
  explicit JointTask(const RobotSystem& robot, std::string name = "joint");
};

}  // namespace rpc::wbc
