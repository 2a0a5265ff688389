// LocomotionPlan: a DCM walking plan (plain data; on the wire: LOCOMOTION_PLAN,
// rpc::locomotion_plan_t). Times are seconds from t_start (robot time, s). Footsteps are sole
// poses in the world; phases follow ContactPhase (step_index =
// landing footstep of a swing, -1 otherwise); dcm / com are cubic Hermite
// pieces covering [0, duration] in order.
// Real-time: reserve() sizes everything; copying a plan of at most the reserved
// size into a reserved LocomotionPlan (operator=) does not allocate.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "rpc/planning/contact_phase.hpp"
#include "rpc/planning/footstep.hpp"
#include "rpc/planning/hermite_segment.hpp"

namespace rpc::planning {

struct LocomotionPlan {
  int request_id = -1;
  int64_t seq = 0;        ///< seq of the request it answers
  bool accepted = true;
  std::string reason;     ///< why a request was refused (accepted == false)
  double t_start = 0.0;   ///< robot time of plan time 0, s
  double duration = 0.0;  ///< s
  double omega = 1.0;     ///< LIPM natural frequency, 1/s
  std::vector<Footstep> footsteps;
  std::vector<ContactPhase> phases;
  std::vector<HermiteSegment> dcm, com;
  Eigen::Vector3d final_pelvis_pos = Eigen::Vector3d::Zero();
  Eigen::Quaterniond final_pelvis_quat = Eigen::Quaterniond::Identity();

  void reserve(int max_steps, int max_segments) {
    footsteps.reserve(static_cast<std::size_t>(max_steps));
    phases.reserve(static_cast<std::size_t>(2 * max_steps + 2));
    dcm.reserve(static_cast<std::size_t>(max_segments));
    com.reserve(static_cast<std::size_t>(max_segments));
  }
  double t_end() const { return t_start + duration; }
};

}  // namespace rpc::planning
