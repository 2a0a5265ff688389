// PlanBuilder: one PlanRequest -> one LocomotionPlan (the planner node's algorithm; plain data,
// no LCM).
//
//   1. validate: 0 <= num_steps <= max_steps (0: configured default), every number
//      finite, unit quaternions (1e-3), stance soles
//      min_stance_width <= |p_L - p_R|_xy <= max_stance_width and
//      |z_L - z_R| <= max_stance_height_diff, t_start >= t_request;
//      otherwise accepted = false and `reason` says which check failed;
//   2. footsteps = FootstepGenerator(command, stance soles) with num_steps (or
//      in_place_steps for step-in-place when the request says 0); walk-velocity: increments
//      (vx T, vy T, yaw_rate T) per footstep, T = t_ss + t_ds, velocity.horizon of them
//      (validated against velocity.max_step_length / max_step_turn and the lateral
//      step_width - min_separation); a request with continue_from != kStanding continues a walk
//      (FootstepGenerator::generate_continuation, always ending with a closing step;
//      walk-stop is that closing step alone). DCM plan =
//      DcmPlanner.plan(0, {com, dcm, dcm_vel}, stance, footsteps, t_transfer) — plan times are
//      seconds from t_plan_start; DCM and CoM exported as Hermite pieces of at
//      most segment_resolution;
//   3. final pelvis: the request's base pose moved rigidly with the mid-feet
//      frame M (midpoint of the soles, mean yaw): X_final = M_end M_0^-1 X_base.
// Not real-time: build() allocates (plan vectors). Thread-compatible.
#pragma once

#include <string>
#include <vector>

#include "rpc/planner/planner_config.hpp"
#include "rpc/planning/dcm_planner.hpp"
#include "rpc/planning/footstep_generator.hpp"
#include "rpc/planning/locomotion_plan.hpp"
#include "rpc/planning/plan_request.hpp"

namespace rpc::planner {

class PlanBuilder {
 public:
  explicit PlanBuilder(const PlannerConfig& cfg);

  /// Fills `out` (request_id, seq, t_start, accepted, reason, plan). Returns out.accepted.
  bool build(const rpc::planning::PlanRequest& req, rpc::planning::LocomotionPlan& out);
  const std::vector<rpc::planning::Footstep>& last_footsteps() const { return steps_; }
  const rpc::planning::DcmPlanner& dcm() const { return dcm_; }

 private:
  bool validate(const rpc::planning::PlanRequest& req, std::string& reason) const;
  /// Body increment per footstep and number of increments for the request's command.
  void increments(const rpc::planning::PlanRequest& req, double& dx, double& dy, double& dyaw, int& n) const;
  void fill_plan(const rpc::planning::PlanRequest& req, rpc::planning::LocomotionPlan& out);
  void fill_final_pelvis(const rpc::planning::PlanRequest& req, rpc::planning::LocomotionPlan& out) const;

  PlannerConfig cfg_;
  rpc::planning::FootstepGenerator generator_;
  rpc::planning::DcmPlanner dcm_;
  std::vector<rpc::planning::Footstep> steps_;
};

}  // namespace rpc::planner
