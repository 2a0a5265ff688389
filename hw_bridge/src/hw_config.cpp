#include "rpc/hw_bridge/hw_config.hpp"

#include "rpc/can/bridge_config_loader.hpp"
#include "rpc/bridge/bridge_settings.hpp"
#include "rpc/config/config.hpp"

namespace rpc::hw_bridge {
namespace {

using rpc::config::Config;
using rpc::config::ConfigError;

ImuConfig parse_imu(const Config& c) {
  ImuConfig imu;
  c.check_keys({"source", "channel", "timeout", "stale_action"});
  const std::string source = c.get_or<std::string>("source", "lcm");
  if (source == "none") {
    imu.source = ImuSource::kNone;
  } else if (source != "lcm") {
    throw ConfigError(c.where("source", "expected lcm or none, got '" + source + "'"));
  }
  imu.channel = c.get_or<std::string>("channel", imu.channel);
  imu.timeout_s = c.get_or<double>("timeout", imu.timeout_s);
  if (!(imu.timeout_s > 0.0)) throw ConfigError(c.where("timeout", "must be > 0"));
  const std::string action = c.get_or<std::string>("stale_action", "flag");
  if (action == "fault") {
    imu.stale_action = StaleAction::kFault;
  } else if (action != "flag") {
    throw ConfigError(c.where("stale_action", "expected fault or flag, got '" + action + "'"));
  }
  return imu;
}

FootForceConfig parse_foot_force(const Config& c) {
  FootForceConfig f;
  c.check_keys({"source", "channel", "timeout"});
  const std::string source = c.get_or<std::string>("source", "none");
  if (source != "none" && source != "lcm") {
    throw ConfigError(c.where("source", "expected lcm or none, got '" + source + "'"));
  }
  f.lcm = source == "lcm";
  f.channel = c.get_or<std::string>("channel", f.channel);
  f.timeout_s = c.get_or<double>("timeout", f.timeout_s);
  if (!(f.timeout_s > 0.0)) throw ConfigError(c.where("timeout", "must be > 0"));
  return f;
}

TransportConfig parse_transport(const Config& c, const rpc::can::BridgeConfig& can) {
  TransportConfig t;
  const std::string kind = c.get<std::string>("transport");
  if (kind == "socketcan") {
    t.kind = TransportKind::kSocketCan;
  } else if (kind != "udp") {
    throw ConfigError(c.where("transport", "expected udp or socketcan, got '" + kind + "'"));
  }
  if (c.has("socketcan")) {  // interface per bus: only the buses the file declares
    std::vector<std::string> names;
    for (const auto& bus : can.buses) names.push_back(bus.name);
    c.child("socketcan").check_keys(names);
  }
  for (const auto& bus : can.buses) {
    const std::string key = "socketcan." + bus.name;
    t.interfaces.push_back(c.has(key) ? c.get<std::string>(key) : bus.name);
  }
  if (c.has("udp")) {
    const Config u = c.child("udp");
    u.check_keys({"host", "port_base"});
    t.udp_host = u.get_or<std::string>("host", t.udp_host);
    t.udp_port_base = u.get_or<int>("port_base", t.udp_port_base);
    if (t.udp_port_base < 1024 || t.udp_port_base > 65000) {
      throw ConfigError(u.where("port_base", "must be in 1024..65000"));
    }
  }
  return t;
}

}  // namespace

HwBridgeConfig load_hw_config(const std::string& path) {
  const Config c = Config::load(path);
  c.check_keys({"robot", "bridge", "reply_wait", "lockstep_reply_wait", "startup_timeout", "imu", "foot_force",
                "transport", "socketcan", "udp", "safety", "buses", "motor_defaults", "motors"});
  HwBridgeConfig h;
  h.file = path;
  h.description = rpc::robot::load_robot_of(c);
  h.robot = h.description.name;
  h.can = rpc::can::parseBridgeConfig(c);
  if (c.has("safety.servo_dt")) c.fail("safety.servo_dt", "the servo period is the robot file's servo_dt");
  if (c.has("safety.gain_ramp_time")) {
    c.fail("safety.gain_ramp_time", "the gain ramp is the bridge policy's (the robot file's safety.gain_ramp_time)");
  }
  h.can.safety.servo_dt = h.description.servo_dt;
  h.can.safety.gain_ramp_time = 0.0;  // BridgePolicy ramps (one policy for both bridges)
  h.bridge = rpc::bridge::load_bridge_settings(c, h.description);
  h.lockstep = h.bridge.lockstep;
  h.reply_wait_s = c.get_or<double>("reply_wait", h.reply_wait_s);
  h.startup_timeout_s = c.get_or<double>("startup_timeout", h.startup_timeout_s);
  h.lockstep_reply_wait_s = c.get_or<double>("lockstep_reply_wait", h.lockstep_reply_wait_s);
  if (!(h.lockstep_reply_wait_s > 0.0)) c.fail("lockstep_reply_wait", "must be > 0");
  if (h.reply_wait_s < 0.0 || h.reply_wait_s > h.can.safety.servo_dt) {
    c.fail("reply_wait", "must be in [0, the robot's servo_dt]");
  }
  h.num_feet = h.description.num_feet();
  h.foot_frames = h.description.foot_frames();
  h.coupled = h.description.couplings;
  h.urdf = h.description.urdf;
  h.floating_base = h.description.floating_base;
  if (c.has("imu")) h.imu = parse_imu(c.child("imu"));
  if (c.has("foot_force")) h.foot_force = parse_foot_force(c.child("foot_force"));
  h.transport = parse_transport(c, h.can);
  return h;
}

}  // namespace rpc::hw_bridge
