#include "rpc/bridge/bridge_settings.hpp"

namespace rpc::bridge {

using rpc::config::Config;

BridgeSettings load_bridge_settings(const Config& cfg, const rpc::robot::RobotDescription& robot) {
  BridgeSettings s;
  s.command_timeout_s = robot.safety.command_timeout;
  s.hold_time_s = robot.safety.hold_time;
  s.gain_ramp_time_s = robot.safety.gain_ramp_time;
  s.shutdown_damping_s = robot.safety.shutdown_damping_time;
  s.damping_kd = robot.safety.damping_kd;
  if (!cfg.has("bridge")) return s;
  const Config b = cfg.child("bridge");
  b.check_keys({"mode", "lockstep_timeout", "max_rtf"});
  const std::string mode = b.get_or<std::string>("mode", "lockstep");
  if (mode != "lockstep" && mode != "realtime") b.fail("mode", "expected lockstep or realtime, got '" + mode + "'");
  s.lockstep = mode == "lockstep";
  s.lockstep_timeout_s = b.get_or<double>("lockstep_timeout", s.lockstep_timeout_s);
  if (!(s.lockstep_timeout_s > 0.0)) b.fail("lockstep_timeout", "must be > 0");
  s.max_rtf = b.get_or<double>("max_rtf", s.max_rtf);
  if (!(s.max_rtf >= 0.0)) b.fail("max_rtf", "must be >= 0 (0: unlimited)");
  return s;
}

JointLimits limits_of(const rpc::robot::RobotDescription& robot) {
  return JointLimits{robot.q_min, robot.q_max, robot.qd_max, robot.effort_max};
}

}  // namespace rpc::bridge
