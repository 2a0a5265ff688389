#include "rpc/controller/mpc_locomotion_config.hpp"

#include <stdexcept>

#include "rpc/config/config.hpp"
#include "rpc/robot/robot_description.hpp"

namespace rpc::controller {

using rpc::config::Config;
using rpc::config::ConfigError;

namespace {

double positive(const Config& c, const char* key, double fallback) {
  const double v = c.get_or<double>(key, fallback);
  if (!(v > 0.0)) throw ConfigError(c.where(key, "must be > 0"));
  return v;
}

double non_negative(const Config& c, const char* key, double fallback) {
  const double v = c.get_or<double>(key, fallback);
  if (!(v >= 0.0)) throw ConfigError(c.where(key, "must be >= 0"));
  return v;
}

Eigen::Vector3d positive3(const Config& c, const char* key, const Eigen::Vector3d& fallback) {
  if (!c.has(key)) return fallback;
  const Eigen::Vector3d v = c.get_eigen(key, 3);
  if (!(v.array() > 0.0).all()) throw ConfigError(c.where(key, "every value must be > 0"));
  return v;
}

}  // namespace

void load_mpc_locomotion_config(const Config& m, const rpc::robot::RobotDescription& robot,
                                MpcLocomotionConfig& cfg) {
  m.check_keys({"feet", "horizon", "dt", "gait", "gait_period", "height", "start_delay", "state_weight",
                "terminal_weight_scale", "input_weight", "wbic", "force_ramp", "swing", "foot_placement",
                "contact_events", "velocity", "position_error_max", "yaw_error_max", "stop", "double_support",
                "body_reference", "ihwbc", "inertia", "angular_velocity", "process"});
  for (const Config& f : m.list("feet")) {
    f.check_keys({"contact", "pos_task", "ori_task", "foothold"});
    MpcFootSpec s;
    s.contact = f.get<std::string>("contact");
    s.state_index = robot.foot_index(s.contact);
    if (s.state_index < 0) f.fail("contact", "'" + s.contact + "' is not a foot of " + robot.file);
    for (const MpcFootSpec& o : cfg.feet) {
      if (o.contact == s.contact) f.fail("contact", "'" + s.contact + "' listed twice");
    }
    s.pos_task = f.get<std::string>("pos_task");
    s.ori_task = f.get_or<std::string>("ori_task", "");
    if (f.has("foothold")) {
      s.has_foothold = true;
      s.foothold = f.get_eigen("foothold", 2);
    }
    cfg.feet.push_back(s);
  }
  if (cfg.feet.empty()) throw ConfigError(m.where("feet", "needs at least one foot"));
  cfg.horizon = m.get_or<int>("horizon", cfg.horizon);
  if (cfg.horizon < 1 || cfg.horizon > 50) throw ConfigError(m.where("horizon", "must be in [1, 50]"));
  cfg.dt = positive(m, "dt", cfg.dt);
  if (cfg.dt < 0.005 || cfg.dt > 0.1) throw ConfigError(m.where("dt", "must be in [0.005, 0.1] s"));
  cfg.gait = m.get_or<std::string>("gait", cfg.gait);
  if (cfg.gait != "stand" && cfg.gait != "trot" && cfg.gait != "walk" && cfg.gait != "bound" &&
      cfg.gait != "biped_walk") {
    throw ConfigError(m.where("gait", "unknown gait '" + cfg.gait + "' (stand, trot, walk, bound, biped_walk)"));
  }
  if (cfg.gait == "biped_walk" && cfg.feet.size() != 2) {
    throw ConfigError(m.where("feet", "the gait 'biped_walk' needs 2 feet (left, right)"));
  }
  if (cfg.gait != "stand" && cfg.gait != "biped_walk" && cfg.feet.size() != 4) {
    throw ConfigError(m.where("feet", "the quadruped gait '" + cfg.gait + "' needs 4 feet (fl, fr, hl, hr)"));
  }
  cfg.gait_period = positive(m, "gait_period", cfg.gait_period);
  cfg.double_support = non_negative(m, "double_support", cfg.double_support);
  if (cfg.gait == "biped_walk" && !(cfg.gait_period > 2.0 * cfg.double_support)) {
    throw ConfigError(m.where("double_support", "must be < gait_period / 2 (gait_period = 2 (t_ss + t_ds))"));
  }
  const std::string body = m.get_or<std::string>("body_reference", "command");
  if (body != "command" && body != "mpc") throw ConfigError(m.where("body_reference", "must be command or mpc"));
  cfg.body_from_mpc = body == "mpc";
  const std::string inertia = m.get_or<std::string>("inertia", "nominal");
  if (inertia != "nominal" && inertia != "predicted") throw ConfigError(m.where("inertia", "must be nominal or predicted"));
  cfg.predicted_inertia = inertia == "predicted";
  const std::string omega = m.get_or<std::string>("angular_velocity", "base");
  if (omega != "base" && omega != "average") throw ConfigError(m.where("angular_velocity", "must be base or average"));
  cfg.average_omega = omega == "average";
  if (m.has("ihwbc")) {
    const Config w = m.child("ihwbc");
    w.check_keys({"lambda_rf"});
    cfg.lambda_rf = non_negative(w, "lambda_rf", cfg.lambda_rf);
  }
  cfg.height = non_negative(m, "height", cfg.height);
  cfg.start_delay = non_negative(m, "start_delay", cfg.start_delay);
  if (m.has("state_weight")) {
    const Eigen::VectorXd w = m.get_eigen("state_weight", 12);
    if (!(w.array() >= 0.0).all()) throw ConfigError(m.where("state_weight", "every value must be >= 0"));
    cfg.state_weight = w;
  }
  cfg.terminal_weight_scale = positive(m, "terminal_weight_scale", cfg.terminal_weight_scale);
  cfg.input_weight = positive(m, "input_weight", cfg.input_weight);
  if (m.has("wbic")) {
    const Config w = m.child("wbic");
    w.check_keys({"w_floating", "w_rf"});
    cfg.w_floating = positive(w, "w_floating", cfg.w_floating);
    cfg.w_rf = positive(w, "w_rf", cfg.w_rf);
  }
  cfg.force_ramp = positive(m, "force_ramp", cfg.force_ramp);
  if (m.has("swing")) {
    const Config s = m.child("swing");
    s.check_keys({"apex_height", "liftoff_speed", "touchdown_speed", "search_speed", "max_search_depth",
                  "touchdown_depth", "touchdown_height"});
    cfg.swing.apex_height = positive(s, "apex_height", cfg.swing.apex_height);
    cfg.swing.liftoff_speed = non_negative(s, "liftoff_speed", cfg.swing.liftoff_speed);
    cfg.swing.touchdown_speed = non_negative(s, "touchdown_speed", cfg.swing.touchdown_speed);
    cfg.swing.search_speed = non_negative(s, "search_speed", cfg.swing.search_speed);
    cfg.swing.max_search_depth = non_negative(s, "max_search_depth", cfg.swing.max_search_depth);
    cfg.touchdown_depth = non_negative(s, "touchdown_depth", cfg.touchdown_depth);
    cfg.touchdown_height = non_negative(s, "touchdown_height", cfg.touchdown_height);
  }
  if (m.has("foot_placement")) {
    const Config p = m.child("foot_placement");
    p.check_keys({"rule", "k_velocity", "k_capture", "k_centrifugal", "max_reach"});
    const std::string rule = p.get_or<std::string>("rule", "raibert");
    if (rule == "raibert") {
      cfg.foot_placement.rule = rpc::mpc::FootholdRule::kRaibert;
    } else if (rule == "capture_point") {
      if (cfg.gait != "biped_walk") {
        throw ConfigError(p.where("rule", "capture_point needs the gait biped_walk (two alternating feet)"));
      }
      cfg.foot_placement.rule = rpc::mpc::FootholdRule::kCapturePoint;
    } else {
      throw ConfigError(p.where("rule", "unknown rule '" + rule + "' (raibert, capture_point)"));
    }
    cfg.foot_placement.k_velocity = non_negative(p, "k_velocity", cfg.foot_placement.k_velocity);
    cfg.foot_placement.k_capture = non_negative(p, "k_capture", cfg.foot_placement.k_capture);
    cfg.foot_placement.k_centrifugal = non_negative(p, "k_centrifugal", cfg.foot_placement.k_centrifugal);
    cfg.foot_placement.max_reach = positive(p, "max_reach", cfg.foot_placement.max_reach);
  }
  if (m.has("contact_events")) {
    const Config e = m.child("contact_events");
    e.check_keys({"early_min_progress", "late_timeout"});
    cfg.contact_events.early_min_progress = e.get_or<double>("early_min_progress", cfg.contact_events.early_min_progress);
    if (!(cfg.contact_events.early_min_progress >= 0.0 && cfg.contact_events.early_min_progress <= 1.0)) {
      throw ConfigError(e.where("early_min_progress", "must be in [0, 1]"));
    }
    cfg.contact_events.late_timeout = non_negative(e, "late_timeout", cfg.contact_events.late_timeout);
  }
  if (m.has("velocity")) {
    const Config v = m.child("velocity");
    v.check_keys({"max", "accel"});
    cfg.max_velocity = positive3(v, "max", cfg.max_velocity);
    cfg.max_accel = positive3(v, "accel", cfg.max_accel);
  }
  cfg.position_error_max = positive(m, "position_error_max", cfg.position_error_max);
  cfg.yaw_error_max = positive(m, "yaw_error_max", cfg.yaw_error_max);
  if (m.has("stop")) {
    const Config s = m.child("stop");
    s.check_keys({"speed", "settle_time"});
    cfg.stop_speed = positive(s, "speed", cfg.stop_speed);
    cfg.settle_time = non_negative(s, "settle_time", cfg.settle_time);
  }
  if (m.has("process")) {
    const Config p = m.child("process");
    p.check_keys({"enabled", "plan_timeout", "max_misses"});
    cfg.process = p.get_or<bool>("enabled", cfg.process);
    cfg.process_timeout = positive(p, "plan_timeout", cfg.process_timeout);
    if (cfg.process_timeout > 1.5) throw ConfigError(p.where("plan_timeout", "must be <= 1.5 s (below the bridge's lockstep timeout)"));
    cfg.process_max_misses = p.get_or<int>("max_misses", cfg.process_max_misses);
    if (cfg.process_max_misses < 1) throw ConfigError(p.where("max_misses", "must be >= 1"));
  }
  try {
    cfg.swing.validate();
    cfg.contact_events.validate();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(m.where("swing", e.what()));
  }
}

}  // namespace rpc::controller
