// Configuration of the operator console and rpc_send (config/operator/console.yaml).
//
//   gains:    {kp: {min, max}, kd: {min, max}, weight: {min, max},
//              max_values: N, max_ramp_time: s, tasks: [names] (empty: any)}
//   mpc_step: {vx: m/s, vy: m/s, yaw_rate: rad/s}
//   stale_after: s     ack_timeout: s
//
// Every key is optional (defaults below); unknown keys and inconsistent values
// (min > max, max_values < 1, negative times) throw rpc::config::ConfigError
// naming "<file>: <key>". Loaded once at start-up.
#pragma once

#include <string>
#include <vector>

#include "rpc/config/config.hpp"

namespace rpc::operator_console {

/// Closed interval of accepted gain values.
struct FieldBounds {
  double min = 0.0;
  double max = 0.0;
  bool contains(double v) const { return v >= min && v <= max; }
};

struct GainsLimits {
  FieldBounds kp{0.0, 5000.0};
  FieldBounds kd{0.0, 500.0};
  FieldBounds weight{0.0, 1e4};
  int max_values = 6;
  double max_ramp_time_s = 10.0;
  std::vector<std::string> tasks;  // empty: any task name
};

/// Velocity increments of the mpc-*-up/down commands.
struct MpcSteps {
  double vx = 0.05;       // [m/s]
  double vy = 0.05;       // [m/s]
  double yaw_rate = 0.1;  // [rad/s]
};

struct ConsoleConfig {
  GainsLimits gains;
  MpcSteps mpc;
  double stale_after_s = 1.0;
  double ack_timeout_s = 2.0;
};

/// Reads and validates a console config map (see the file comment).
ConsoleConfig console_config_from(const rpc::config::Config& cfg);
/// Loads `path`; throws ConfigError naming file and key.
ConsoleConfig load_console_config(const std::string& path);
/// `RPC_SOURCE_DIR`/config/operator/console.yaml, the default of both tools.
std::string default_console_config_path();

}  // namespace rpc::operator_console
