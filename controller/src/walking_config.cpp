#include "rpc/controller/walking_config.hpp"

#include "rpc/config/config.hpp"
#include "rpc/robot/robot_description.hpp"

namespace rpc::controller {

using rpc::config::Config;
using rpc::config::ConfigError;

void load_walking_config(const Config& w, const rpc::robot::RobotDescription& robot, WalkingConfig& cfg) {
  w.check_keys({"feet", "swing_height", "plan_margin", "plan_timeout", "touchdown_height",
                "touchdown_min_phase", "search_speed", "max_search_depth", "slope_tolerance", "plane_tolerance", "max_steps", "dcm_feedback", "max_velocity", "velocity_ramp", "weight_ramp"});
  bool seen_left = false, seen_right = false;
  for (const Config& f : w.list("feet")) {
    f.check_keys({"contact", "pos_task", "ori_task"});
    WalkingFootSpec s;
    s.contact = f.get<std::string>("contact");
    const int foot = robot.foot_index(s.contact);
    if (foot < 0) f.fail("contact", "'" + s.contact + "' is not a foot of " + robot.file);
    const rpc::robot::Side side = robot.feet[static_cast<std::size_t>(foot)].side;
    if (side == rpc::robot::Side::kNone) f.fail("contact", "foot '" + s.contact + "' has no side in " + robot.file);
    s.left = side == rpc::robot::Side::kLeft;
    bool& seen = s.left ? seen_left : seen_right;
    if (seen) f.fail("contact", "a second " + std::string(s.left ? "left" : "right") + " foot");
    seen = true;
    s.pos_task = f.get<std::string>("pos_task");
    s.ori_task = f.get<std::string>("ori_task");
    cfg.feet.push_back(s);
  }
  if (!(seen_left && seen_right))
    throw ConfigError(w.where("feet", "needs one left and one right foot"));
  cfg.swing_height = w.get_or<double>("swing_height", cfg.swing_height);
  cfg.plan_margin = w.get_or<double>("plan_margin", cfg.plan_margin);
  cfg.plan_timeout = w.get_or<double>("plan_timeout", cfg.plan_timeout);
  cfg.touchdown_height = w.get_or<double>("touchdown_height", cfg.touchdown_height);
  cfg.touchdown_min_phase = w.get_or<double>("touchdown_min_phase", cfg.touchdown_min_phase);
  cfg.max_steps = w.get_or<int>("max_steps", cfg.max_steps);
  for (auto [key, v] : {std::pair<const char*, double*>{"search_speed", &cfg.search_speed},
                        {"max_search_depth", &cfg.max_search_depth}, {"slope_tolerance", &cfg.slope_tolerance},
                        {"plane_tolerance", &cfg.plane_tolerance}}) {
    *v = w.get_or<double>(key, *v);
    if (!(*v >= 0.0)) throw ConfigError(w.where(key, "must be >= 0"));
  }
  cfg.dcm_feedback = w.get_or<double>("dcm_feedback", cfg.dcm_feedback);
  if (!(cfg.swing_height > 0.0)) throw ConfigError(w.where("swing_height", "must be > 0"));
  if (!(cfg.plan_margin > 0.0)) throw ConfigError(w.where("plan_margin", "must be > 0"));
  if (!(cfg.plan_timeout > 0.0)) throw ConfigError(w.where("plan_timeout", "must be > 0"));
  if (!(cfg.touchdown_min_phase >= 0.0 && cfg.touchdown_min_phase <= 1.0)) {
    throw ConfigError(w.where("touchdown_min_phase", "must be in [0, 1]"));
  }
  if (cfg.max_steps < 1 || cfg.max_steps > 64)
    throw ConfigError(w.where("max_steps", "must be in [1, 64]"));
  if (!(cfg.dcm_feedback >= 0.0)) throw ConfigError(w.where("dcm_feedback", "must be >= 0"));
  cfg.weight_ramp = w.get_or<double>("weight_ramp", cfg.weight_ramp);
  if (!(cfg.weight_ramp >= 0.0 && cfg.weight_ramp <= 0.5)) throw ConfigError(w.where("weight_ramp", "must be in [0, 0.5] s"));
  for (const char* key : {"max_velocity", "velocity_ramp"}) {
    if (!w.has(key)) continue;
    const std::vector<double> v = w.get_vector<double>(key, 3);
    if (!(v[0] >= 0.0 && v[1] >= 0.0 && v[2] >= 0.0))
      throw ConfigError(w.where(key, "must be three numbers >= 0: vx, vy, yaw rate"));
    (std::string(key) == "max_velocity" ? cfg.max_velocity : cfg.velocity_ramp) = Eigen::Vector3d(v[0], v[1], v[2]);
  }
}

}  // namespace rpc::controller
