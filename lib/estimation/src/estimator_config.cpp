#include "rpc/estimation/estimator_config.hpp"

#include <cmath>

#include "rpc/config/config.hpp"
#include "rpc/robot/robot_description.hpp"

namespace rpc::estimation {

using rpc::config::Config;
using rpc::config::ConfigError;

namespace {

double positive(const Config& c, const char* key, double fallback) {
  const double v = c.get_or<double>(key, fallback);
  if (!(v > 0.0) || !std::isfinite(v))
    throw ConfigError(c.where(key, "must be a finite number > 0"));
  return v;
}

void load_contact(const Config& c, ContactConfig& out) {
  c.check_keys({"force_on", "force_off", "source"});
  out.force_on = positive(c, "force_on", out.force_on);
  out.force_off = positive(c, "force_off", out.force_off);
  if (!(out.force_off < out.force_on))
    throw ConfigError(c.where("force_off", "must be < force_on (hysteresis)"));
  const std::string src = c.get_or<std::string>("source", "force");
  if (src == "force") {
    out.source = ContactSource::kForce;
  } else if (src == "schedule") {
    out.source = ContactSource::kSchedule;
  } else {
    throw ConfigError(c.where("source", "expected force or schedule, got '" + src + "'"));
  }
}

void load_simple(const Config& c, SimpleConfig& out) {
  c.check_keys({"velocity_filter", "cutoff_hz", "window"});
  const std::string f = c.get_or<std::string>("velocity_filter", "lowpass");
  if (f == "lowpass") {
    out.filter = VelocityFilterType::kLowPass;
  } else if (f == "moving_average") {
    out.filter = VelocityFilterType::kMovingAverage;
  } else {
    throw ConfigError(
        c.where("velocity_filter", "expected lowpass or moving_average, got '" + f + "'"));
  }
  out.cutoff_hz = positive(c, "cutoff_hz", out.cutoff_hz);
  out.window = c.get_or<int>("window", out.window);
  if (out.window < 1 || out.window > 256)
    throw ConfigError(c.where("window", "must be in [1, 256]"));
}

void load_kf(const Config& c, KfConfig& out) {
  c.check_keys({"accel_std", "foot_stance_std", "foot_swing_std", "kin_pos_std", "kin_vel_std",
                "swing_meas_factor", "init_pos_std", "init_vel_std"});
  out.accel_std = positive(c, "accel_std", out.accel_std);
  out.foot_stance_std = positive(c, "foot_stance_std", out.foot_stance_std);
  out.foot_swing_std = positive(c, "foot_swing_std", out.foot_swing_std);
  out.kin_pos_std = positive(c, "kin_pos_std", out.kin_pos_std);
  out.kin_vel_std = positive(c, "kin_vel_std", out.kin_vel_std);
  out.swing_meas_factor = positive(c, "swing_meas_factor", out.swing_meas_factor);
  out.init_pos_std = positive(c, "init_pos_std", out.init_pos_std);
  out.init_vel_std = positive(c, "init_vel_std", out.init_vel_std);
  if (out.swing_meas_factor < 1.0) throw ConfigError(c.where("swing_meas_factor", "must be >= 1"));
}

EstimatorMode parse_mode(const Config& c) {
  const std::string m = c.get<std::string>("mode");
  if (m == "kf") return EstimatorMode::kKf;
  if (m == "simple") return EstimatorMode::kSimple;
  if (m == "cheater") return EstimatorMode::kCheater;
  throw ConfigError(c.where("mode", "expected kf, simple or cheater, got '" + m + "'"));
}

EstimatorConfig from_config(const Config& c) {
  c.check_keys({"robot", "mode", "initial_base_xy", "contact", "simple", "kf"});
  EstimatorConfig e;
  e.file = c.file();
  e.mode = parse_mode(c);
  const rpc::robot::RobotDescription robot = rpc::robot::load_robot_of(c);
  if (!robot.floating_base) c.fail("robot", robot.name + " has a fixed base: nothing to estimate");
  e.model = robot.model;
  e.urdf = robot.urdf;
  e.imu_frame = robot.imu_frame;
  e.foot_frames = robot.foot_frames();
  if (e.foot_frames.empty() || static_cast<int>(e.foot_frames.size()) > kMaxFeet) {
    c.fail("robot", robot.file + ": expected 1 to " + std::to_string(kMaxFeet) + " feet");
  }
  const auto type = robot.feet.front().type;
  for (const auto& f : robot.feet) {
    if (f.type != type || f.ground_height != robot.feet.front().ground_height) {
      c.fail("robot", robot.file + ": the estimator needs feet of one type and ground height");
    }
  }
  e.foot_type = type == rpc::robot::FootType::kSurface ? FootType::kSurface : FootType::kPoint;
  e.foot_ground_height = robot.feet.front().ground_height;
  if (c.has("initial_base_xy")) e.initial_base_xy = c.get_eigen("initial_base_xy", 2);
  e.servo_dt = robot.servo_dt;
  e.gravity = robot.gravity();
  e.com_height_nominal = robot.com_height;
  if (c.has("contact")) load_contact(c.child("contact"), e.contact);
  if (c.has("simple")) load_simple(c.child("simple"), e.simple);
  if (c.has("kf")) load_kf(c.child("kf"), e.kf);
  return e;
}

}  // namespace

EstimatorConfig load_estimator_config(const std::string& path) {
  return from_config(Config::load(path));
}

EstimatorConfig parse_estimator_config(const std::string& yaml, const std::string& name) {
  return from_config(Config::from_string(yaml, name));
}

const char* to_string(EstimatorMode mode) {
  switch (mode) {
    case EstimatorMode::kCheater:
      return "cheater";
    case EstimatorMode::kSimple:
      return "simple";
    case EstimatorMode::kKf:
      return "kf";
  }
  return "?";
}

}  // namespace rpc::estimation
