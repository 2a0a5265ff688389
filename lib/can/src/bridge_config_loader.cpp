#include "rpc/can/bridge_config_loader.hpp"

#include <set>
#include <utility>

namespace rpc::can {
namespace {

using rpc::config::Config;

void positive(const Config& c, const std::string& key, double x) {
  if (!(x > 0.0)) c.fail(key, "must be > 0");
}

void read_range(const Config& c, const std::string& key, double& lo, double& hi) {
  if (!c.has(key)) return;
  const auto v = c.get_vector<double>(key, 2);
  if (!(v[0] < v[1])) c.fail(key, "min must be < max");
  lo = v[0];
  hi = v[1];
}

MotorRanges parse_ranges(const Config& m) {
  MotorRanges r;
  if (!m.has("ranges")) return r;
  const Config c = m.child("ranges");
  c.check_keys({"p", "v", "t", "i", "kp_max", "kd_max"});
  read_range(c, "p", r.p_min, r.p_max);
  read_range(c, "v", r.v_min, r.v_max);
  read_range(c, "t", r.t_min, r.t_max);
  r.i_min = r.t_min;
  r.i_max = r.t_max;
  read_range(c, "i", r.i_min, r.i_max);
  r.kp_max = c.get_or<double>("kp_max", r.kp_max);
  r.kd_max = c.get_or<double>("kd_max", r.kd_max);
  positive(c, "kp_max", r.kp_max);
  positive(c, "kd_max", r.kd_max);
  return r;
}

JointLimits parse_limits(const Config& m) {
  JointLimits l;
  if (!m.has("limits")) return l;
  const Config c = m.child("limits");
  c.check_keys({"q", "qd", "tau"});
  read_range(c, "q", l.q_min, l.q_max);
  l.qd_max = c.get_or<double>("qd", l.qd_max);
  l.tau_max = c.get_or<double>("tau", l.tau_max);
  positive(c, "qd", l.qd_max);
  positive(c, "tau", l.tau_max);
  return l;
}

MotorConfig parse_motor(const Config& c) {
  MotorConfig m;
  m.joint = c.get<std::string>("joint");
  m.bus = c.get<std::string>("bus");
  const int id = c.get<int>("can_id");
  if (id < 1 || id > 127) c.fail("can_id", "must be in 1..127, got " + std::to_string(id));
  m.can_id = static_cast<std::uint32_t>(id);
  m.direction = c.get_or<int>("direction", 1);
  if (m.direction != 1 && m.direction != -1) c.fail("direction", "must be 1 or -1");
  m.offset = c.get_or<double>("offset", 0.0);
  m.gear_ratio = c.get_or<double>("gear_ratio", 1.0);
  positive(c, "gear_ratio", m.gear_ratio);
  m.torque_per_reply_unit = c.get_or<double>("torque_per_reply_unit", 1.0);
  m.damping_kd = c.get_or<double>("damping_kd", 1.0);
  if (m.damping_kd < 0.0) c.fail("damping_kd", "must be >= 0");
  m.ranges = parse_ranges(c);
  m.limits = parse_limits(c);
  return m;
}

const std::initializer_list<const char*> kMotorKeys = {
    "joint", "bus", "can_id", "direction", "offset", "gear_ratio", "torque_per_reply_unit",
    "damping_kd", "ranges", "limits"};

SafetyConfig parse_safety(const Config& root) {
  SafetyConfig s;
  if (!root.has("safety")) return s;
  const Config c = root.child("safety");
  c.check_keys({"servo_dt", "max_missed_replies", "command_timeout", "gain_ramp_time",
                "position_margin", "fault_on_motor_error"});
  s.servo_dt = c.get_or<double>("servo_dt", s.servo_dt);
  positive(c, "servo_dt", s.servo_dt);
  s.max_missed_replies = c.get_or<int>("max_missed_replies", 3);
  if (s.max_missed_replies < 1) c.fail("max_missed_replies", "must be >= 1");
  s.command_timeout = c.get_or<double>("command_timeout", 0.05);
  positive(c, "command_timeout", s.command_timeout);
  s.gain_ramp_time = c.get_or<double>("gain_ramp_time", 1.0);
  if (s.gain_ramp_time < 0.0) c.fail("gain_ramp_time", "must be >= 0");
  s.position_margin = c.get_or<double>("position_margin", 0.1);
  s.fault_on_motor_error = c.get_or<bool>("fault_on_motor_error", true);
  return s;
}

BusConfig parse_bus(const Config& c) {
  c.check_keys({"name", "reply_can_id", "reply_length"});
  BusConfig b;
  b.name = c.get<std::string>("name");
  b.reply_can_id = static_cast<std::uint32_t>(c.get_or<int>("reply_can_id", 0));
  b.reply_length = c.get_or<int>("reply_length", 8);
  if (b.reply_length != 6 && b.reply_length != 8) c.fail("reply_length", "must be 6 or 8");
  return b;
}

std::vector<Config> non_empty_list(const Config& root, const std::string& key) {
  std::vector<Config> l = root.list(key);
  if (l.empty()) root.fail(key, "expected a non-empty list");
  return l;
}

std::string index_key(const char* list, std::size_t i, const char* key) {
  return std::string(list) + "[" + std::to_string(i) + "]." + key;
}

void cross_check(const BridgeConfig& c, const Config& root) {
  std::set<std::string> buses, joints;
  std::set<std::pair<std::string, std::uint32_t>> ids;
  for (std::size_t i = 0; i < c.buses.size(); ++i) {
    if (!buses.insert(c.buses[i].name).second) {
      root.fail(index_key("buses", i, "name"), "duplicate bus '" + c.buses[i].name + "'");
    }
  }
  for (std::size_t i = 0; i < c.motors.size(); ++i) {
    const MotorConfig& m = c.motors[i];
    if (!buses.count(m.bus)) root.fail(index_key("motors", i, "bus"), "unknown bus '" + m.bus + "'");
    if (!joints.insert(m.joint).second) {
      root.fail(index_key("motors", i, "joint"), "duplicate joint '" + m.joint + "'");
    }
    if (!ids.insert({m.bus, m.can_id}).second) {
      root.fail(index_key("motors", i, "can_id"),
                "duplicate id " + std::to_string(m.can_id) + " on bus " + m.bus);
    }
  }
}

}  // namespace

BridgeConfig parseBridgeConfig(const Config& root) {
  BridgeConfig c;
  c.source = root.file();
  c.safety = parse_safety(root);
  for (const Config& b : non_empty_list(root, "buses")) c.buses.push_back(parse_bus(b));
  const bool defaults = root.has("motor_defaults");
  if (defaults) root.child("motor_defaults").check_keys(kMotorKeys);
  for (const Config& m : non_empty_list(root, "motors")) {
    m.check_keys(kMotorKeys);
    c.motors.push_back(parse_motor(defaults ? m.with_fallback(root.child("motor_defaults")) : m));
  }
  cross_check(c, root);
  return c;
}

BridgeConfig loadBridgeConfig(const std::string& path) { return parseBridgeConfig(Config::load(path)); }

}  // namespace rpc::can
