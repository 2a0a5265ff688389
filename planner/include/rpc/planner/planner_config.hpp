// Planner configuration (config/planner/<robot>.yaml), validated at start-up;
// errors name the file and the key path.
//
//   robot: humanoid             # the robot file: com_height is the DCM's z_vrp, gravity the model's
//   footsteps: {step_length: 0.12, step_width: 0.2, strafe_length: 0.06, turn_angle: 0.2618,
//               num_steps: 4, min_separation: 0.1}            # rpc::planning::FootstepConfig
//   dcm: {t_transfer: 0.4, t_ds: 0.2, t_ss: 0.6, alpha_ds: 0.5, t_settle: 1.0}
//                                                              # rpc::planning::DcmPlannerConfig
//   in_place_steps: 20          # footsteps of a step-in-place plan (0: footsteps.num_steps)
//   segment_resolution: 0.1     # max length of one exported Hermite piece, s (> 0)
//   max_steps: 20               # largest num_steps a request may ask for (>= 1)
//   max_stance_width: 0.5       # reject when the stance soles are farther apart (xy), m
//   min_stance_width: 0.05      # ... or closer than this, m
//   max_stance_height_diff: 0.05  # ... or at heights differing by more, m
//   max_slope: 0.35               # rad: a continuation's ground normal tilted more is refused
//   velocity:                   # walk-velocity (continuous walking, replanned at each touchdown)
//     horizon: 3                # body increments per plan (+1 closing step), >= 1
//     max_step_length: 0.15     # |vx| T per footstep, m (T = t_ss + t_ds)
//     max_step_turn: 0.25       # |yaw rate| T per footstep, rad (<= pi/2)
//                               # |vy| T is bounded by footsteps.step_width - min_separation
#pragma once

#include <string>

#include "rpc/planning/dcm_planner_config.hpp"
#include "rpc/planning/footstep_config.hpp"

namespace rpc::planner {

struct PlannerConfig {
  std::string file;
  rpc::planning::FootstepConfig footsteps;
  rpc::planning::DcmPlannerConfig dcm;
  int in_place_steps = 0;
  double segment_resolution = 0.1;
  int max_steps = 20;
  double max_stance_width = 0.5;
  double min_stance_width = 0.05;
  double max_stance_height_diff = 0.05;
  double min_ground_normal_z = 0.9394;  ///< cos(max_slope)
  int velocity_horizon = 3;
  double max_step_length = 0.15;
  double max_step_turn = 0.25;
};

/// Loads and validates (ConfigError names file and key).
PlannerConfig load_planner_config(const std::string& path);

}  // namespace rpc::planner
