#include "rpc/planner/planner_config.hpp"

#include <cmath>
#include <stdexcept>

#include "rpc/planning/dcm_planner.hpp"
#include "rpc/planning/footstep_generator.hpp"
#include "rpc/config/config.hpp"
#include "rpc/robot/robot_description.hpp"

namespace rpc::planner {

using rpc::config::Config;
using rpc::config::ConfigError;

PlannerConfig load_planner_config(const std::string& path) {
  const Config c = Config::load(path);
  c.check_keys({"robot", "footsteps", "dcm", "in_place_steps", "segment_resolution", "max_steps",
                "max_stance_width", "min_stance_width", "max_stance_height_diff", "max_slope", "velocity"});
  PlannerConfig cfg;
  cfg.file = path;
  const rpc::robot::RobotDescription robot = rpc::robot::load_robot_of(c);
  const Config f = c.child("footsteps");
  f.check_keys(
      {"step_length", "step_width", "strafe_length", "turn_angle", "num_steps", "min_separation"});
  auto& fc = cfg.footsteps;
  fc.step_length = f.get<double>("step_length");
  fc.step_width = f.get<double>("step_width");
  fc.strafe_length = f.get<double>("strafe_length");
  fc.turn_angle = f.get<double>("turn_angle");
  fc.num_steps = f.get<int>("num_steps");
  fc.min_separation = f.get_or<double>("min_separation", fc.min_separation);
  try {
    rpc::planning::FootstepGenerator check(fc);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(c.where("footsteps", e.what()));
  }
  const Config d = c.child("dcm");
  d.check_keys({"t_transfer", "t_ds", "t_ss", "alpha_ds", "t_settle"});
  auto& dc = cfg.dcm;
  dc.t_transfer = d.get<double>("t_transfer");
  dc.t_ds = d.get<double>("t_ds");
  dc.t_ss = d.get<double>("t_ss");
  dc.alpha_ds = d.get<double>("alpha_ds");
  dc.t_settle = d.get<double>("t_settle");
  dc.z_vrp = robot.com_height;    // the robot file's CoM height (one number for every process)
  dc.gravity = robot.gravity();   // the model's
  try {
    rpc::planning::DcmPlanner check(dc);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(c.where("dcm", e.what()));
  }
  cfg.segment_resolution = c.get_or<double>("segment_resolution", cfg.segment_resolution);
  cfg.max_steps = c.get_or<int>("max_steps", cfg.max_steps);
  cfg.in_place_steps = c.get_or<int>("in_place_steps", 0);
  if (cfg.in_place_steps < 0 || cfg.in_place_steps > cfg.max_steps) {
    throw ConfigError(c.where("in_place_steps", "must be in [0, max_steps]"));
  }
  cfg.max_stance_width = c.get_or<double>("max_stance_width", cfg.max_stance_width);
  cfg.min_stance_width = c.get_or<double>("min_stance_width", cfg.min_stance_width);
  cfg.max_stance_height_diff =
      c.get_or<double>("max_stance_height_diff", cfg.max_stance_height_diff);
  if (!(cfg.segment_resolution > 0.0))
    throw ConfigError(c.where("segment_resolution", "must be > 0"));
  if (cfg.max_steps < 1 || cfg.max_steps > 60)
    throw ConfigError(c.where("max_steps", "must be in [1, 60]"));
  if (fc.num_steps > cfg.max_steps)
    throw ConfigError(c.where("footsteps.num_steps", "exceeds max_steps"));
  if (!(cfg.max_stance_width > cfg.min_stance_width && cfg.min_stance_width >= 0.0)) {
    throw ConfigError(c.where("max_stance_width", "must be > min_stance_width >= 0"));
  }
  if (!(cfg.max_stance_height_diff > 0.0))
    throw ConfigError(c.where("max_stance_height_diff", "must be > 0"));
  const double max_slope = c.get_or<double>("max_slope", std::acos(cfg.min_ground_normal_z));
  if (!(max_slope >= 0.0 && max_slope < 0.5 * M_PI)) throw ConfigError(c.where("max_slope", "must be in [0, pi/2) rad"));
  cfg.min_ground_normal_z = std::cos(max_slope);
  if (c.has("velocity")) {
    const Config v = c.child("velocity");
    v.check_keys({"horizon", "max_step_length", "max_step_turn"});
    cfg.velocity_horizon = v.get_or<int>("horizon", cfg.velocity_horizon);
    cfg.max_step_length = v.get_or<double>("max_step_length", cfg.max_step_length);
    cfg.max_step_turn = v.get_or<double>("max_step_turn", cfg.max_step_turn);
    if (cfg.velocity_horizon < 1 || cfg.velocity_horizon + 1 > cfg.max_steps)
      throw ConfigError(v.where("horizon", "must be in [1, max_steps - 1]"));
    if (!(cfg.max_step_length > 0.0)) throw ConfigError(v.where("max_step_length", "must be > 0"));
    if (!(cfg.max_step_turn > 0.0 && cfg.max_step_turn <= 0.5 * M_PI))
      throw ConfigError(v.where("max_step_turn", "must be in (0, pi/2]"));
  }
  return cfg;
}

}  // namespace rpc::planner
