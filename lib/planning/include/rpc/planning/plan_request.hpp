// PlanRequest: what the controller asks the planner for (plain data; on the wire: PLAN_REQUEST,
// rpc::plan_request_t). Poses in the world frame, SI; times are robot time [s].
#pragma once

#include <Eigen/Geometry>
#include <cstdint>

#include "rpc/planning/walk_command.hpp"

namespace rpc::planning {

struct PlanRequest {
  int request_id = 0;
  int64_t seq = 0;         ///< seq of the tick that asked
  WalkCommand command = WalkCommand::Forward;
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
  /// Continuing a walk: kStanding starts from standing (an initial transfer of the planner's
  /// t_transfer); kLeftLanded / kRightLanded: that foot touched down last, the footsteps
  /// continue from the frame it was placed in and the other foot swings first.
  static constexpr int kStanding = 0, kLeftLanded = 1, kRightLanded = 2;
  int continue_from = kStanding;
  double t_transfer = 0.0;  ///< initial transfer duration, s (0: the planner's t_transfer)
  Eigen::Vector3d dcm_vel = Eigen::Vector3d::Zero();  ///< DCM velocity at t_start, m/s
  /// Walk velocity (Velocity): forward, lateral [m/s] in the heading frame, yaw rate [rad/s].
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  /// Continuing: the normal of the ground plane through the landed foot (world, unit), estimated
  /// from the contacts; the footsteps lie on that plane. Zero means flat (0, 0, 1).
  Eigen::Vector3d ground_normal = Eigen::Vector3d::Zero();
};

}  // namespace rpc::planning
