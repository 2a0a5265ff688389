// PlanRequest: what the controller asks the planner for (plain data; the
// process shell turns it into a PLAN_REQUEST). Poses in the world frame, SI.
// `command` points at a string literal (walk-forward, ..., step-in-place).
#pragma once

#include <Eigen/Geometry>
#include <cstdint>

namespace rpc::controller {

struct PlanRequest {
  int request_id = 0;
  const char* command = "";
  int num_steps = 0;       ///< 0: planner default
  double t_request = 0.0;  ///< robot time of the request, s
  double t_start = 0.0;    ///< robot time the plan must start at, s
  Eigen::Vector3d left_pos = Eigen::Vector3d::Zero(), right_pos = Eigen::Vector3d::Zero();
  Eigen::Quaterniond left_quat = Eigen::Quaterniond::Identity(),
                     right_quat = Eigen::Quaterniond::Identity();
  Eigen::Vector3d com = Eigen::Vector3d::Zero(), com_vel = Eigen::Vector3d::Zero(),
                  dcm = Eigen::Vector3d::Zero();
  Eigen::Vector3d base_pos = Eigen::Vector3d::Zero();
  Eigen::Quaterniond base_quat = Eigen::Quaterniond::Identity();
};

}  // namespace rpc::controller
