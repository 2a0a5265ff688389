#include "rpc/controller/walking_config.hpp"

#include "rpc/config/config.hpp"

namespace rpc::controller {

using rpc::config::Config;
using rpc::config::ConfigError;

void load_walking_config(const Config& w, WalkingConfig& cfg) {
  w.check_keys({"feet", "swing_height", "plan_margin", "plan_timeout", "touchdown_height",
                "touchdown_min_phase", "max_steps", "dcm_feedback"});
  bool seen_left = false, seen_right = false;
  for (const Config& f : w.list("feet")) {
    f.check_keys({"side", "contact", "pos_task", "ori_task"});
    WalkingFootSpec s;
    const std::string side = f.get<std::string>("side");
    if (side != "left" && side != "right")
      throw ConfigError(f.where("side", "expected left or right"));
    s.left = side == "left";
    bool& seen = s.left ? seen_left : seen_right;
    if (seen) throw ConfigError(f.where("side", "duplicate foot side"));
    seen = true;
    s.contact = f.get<std::string>("contact");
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
}

}  // namespace rpc::controller
