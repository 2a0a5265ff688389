#include "rpc/operator_console/console_config.hpp"

namespace rpc::operator_console {
namespace {

using rpc::config::Config;
using rpc::config::ConfigError;

FieldBounds read_bounds(const Config& gains, const char* key, FieldBounds fallback) {
  if (!gains.has(key)) return fallback;
  const Config b = gains.child(key);
  b.check_keys({"min", "max"});
  FieldBounds out{b.get_or<double>("min", fallback.min), b.get_or<double>("max", fallback.max)};
  if (!(out.min <= out.max)) throw ConfigError(gains.where(key, "min must not exceed max"));
  return out;
}

GainsLimits read_gains(const Config& root) {
  GainsLimits g;
  if (!root.has("gains")) return g;
  const Config c = root.child("gains");
  c.check_keys({"kp", "kd", "weight", "max_values", "max_ramp_time", "tasks"});
  g.kp = read_bounds(c, "kp", g.kp);
  g.kd = read_bounds(c, "kd", g.kd);
  g.weight = read_bounds(c, "weight", g.weight);
  g.max_values = c.get_or<int>("max_values", g.max_values);
  if (g.max_values < 1) throw ConfigError(c.where("max_values", "must be at least 1"));
  g.max_ramp_time_s = c.get_or<double>("max_ramp_time", g.max_ramp_time_s);
  if (!(g.max_ramp_time_s >= 0.0)) throw ConfigError(c.where("max_ramp_time", "must be >= 0"));
  if (c.has("tasks")) g.tasks = c.get_vector<std::string>("tasks");
  return g;
}

MpcSteps read_mpc(const Config& root) {
  MpcSteps m;
  if (!root.has("mpc_step")) return m;
  const Config c = root.child("mpc_step");
  c.check_keys({"vx", "vy", "yaw_rate"});
  m.vx = c.get_or<double>("vx", m.vx);
  m.vy = c.get_or<double>("vy", m.vy);
  m.yaw_rate = c.get_or<double>("yaw_rate", m.yaw_rate);
  for (const char* k : {"vx", "vy", "yaw_rate"}) {
    if (c.has(k) && !(c.get<double>(k) > 0.0)) throw ConfigError(c.where(k, "must be > 0"));
  }
  return m;
}

}  // namespace

ConsoleConfig console_config_from(const Config& cfg) {
  cfg.check_keys({"gains", "mpc_step", "stale_after", "ack_timeout"});
  ConsoleConfig out;
  out.gains = read_gains(cfg);
  out.mpc = read_mpc(cfg);
  out.stale_after_s = cfg.get_or<double>("stale_after", out.stale_after_s);
  if (!(out.stale_after_s > 0.0)) throw ConfigError(cfg.where("stale_after", "must be > 0"));
  out.ack_timeout_s = cfg.get_or<double>("ack_timeout", out.ack_timeout_s);
  if (!(out.ack_timeout_s > 0.0)) throw ConfigError(cfg.where("ack_timeout", "must be > 0"));
  return out;
}

ConsoleConfig load_console_config(const std::string& path) {
  return console_config_from(Config::load(path));
}

std::string default_console_config_path() {
  return std::string(RPC_SOURCE_DIR) + "/config/operator/console.yaml";
}

}  // namespace rpc::operator_console
