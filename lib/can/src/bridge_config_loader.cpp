#include "rpc/can/bridge_config_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <set>
#include <utility>

namespace rpc::can {
namespace {

/// A node plus where it came from, so every error can name file and key path.
struct Where {
  const std::string& file;
  std::string path;
  [[noreturn]] void fail(const std::string& what) const {
    throw ConfigError(file + ": " + path + ": " + what);
  }
  Where child(const std::string& key) const {
    return {file, path.empty() ? key : path + "." + key};
  }
  Where index(std::size_t i) const { return {file, path + "[" + std::to_string(i) + "]"}; }
};

template <typename T>
T as(const YAML::Node& n, const Where& w, const char* type_name) {
  if (!n.IsScalar()) w.fail(std::string("expected ") + type_name);
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    w.fail(std::string("expected ") + type_name + ", got '" + n.Scalar() + "'");
  }
}

/// Looks `key` up in `node`, then in `fallback` (motor_defaults); undefined when absent from both.
YAML::Node lookup(const YAML::Node& node, const YAML::Node& fallback, const std::string& key) {
  if (node[key]) return node[key];
  if (fallback && fallback.IsMap() && fallback[key]) return fallback[key];
  return YAML::Node(YAML::NodeType::Undefined);
}

template <typename T>
T required(const YAML::Node& n, const YAML::Node& fb, const Where& w, const std::string& key,
           const char* type_name) {
  const YAML::Node v = lookup(n, fb, key);
  if (!v) w.child(key).fail("missing");
  return as<T>(v, w.child(key), type_name);
}

template <typename T>
T optional(const YAML::Node& n, const YAML::Node& fb, const Where& w, const std::string& key, T def,
           const char* type_name) {
  const YAML::Node v = lookup(n, fb, key);
  return v ? as<T>(v, w.child(key), type_name) : def;
}

void readPair(const YAML::Node& n, const Where& w, double& lo, double& hi) {
  if (!n.IsSequence() || n.size() != 2) w.fail("expected [min, max]");
  lo = as<double>(n[0], w.index(0), "number");
  hi = as<double>(n[1], w.index(1), "number");
  if (!(lo < hi)) w.fail("min must be < max");
}

void positive(double x, const Where& w) {
  if (!(x > 0.0)) w.fail("must be > 0");
}

MotorRanges parseRanges(const YAML::Node& n, const Where& w) {
  MotorRanges r;
  if (!n) return r;
  if (!n.IsMap()) w.fail("expected a map");
  if (n["p"]) readPair(n["p"], w.child("p"), r.p_min, r.p_max);
  if (n["v"]) readPair(n["v"], w.child("v"), r.v_min, r.v_max);
  if (n["t"]) readPair(n["t"], w.child("t"), r.t_min, r.t_max);
  r.i_min = r.t_min;
  r.i_max = r.t_max;
  if (n["i"]) readPair(n["i"], w.child("i"), r.i_min, r.i_max);
  if (n["kp_max"]) r.kp_max = as<double>(n["kp_max"], w.child("kp_max"), "number");
  if (n["kd_max"]) r.kd_max = as<double>(n["kd_max"], w.child("kd_max"), "number");
  positive(r.kp_max, w.child("kp_max"));
  positive(r.kd_max, w.child("kd_max"));
  return r;
}

JointLimits parseLimits(const YAML::Node& n, const Where& w) {
  JointLimits l;
  if (!n) return l;
  if (!n.IsMap()) w.fail("expected a map");
  if (n["q"]) readPair(n["q"], w.child("q"), l.q_min, l.q_max);
  if (n["qd"]) l.qd_max = as<double>(n["qd"], w.child("qd"), "number");
  if (n["tau"]) l.tau_max = as<double>(n["tau"], w.child("tau"), "number");
  positive(l.qd_max, w.child("qd"));
  positive(l.tau_max, w.child("tau"));
  return l;
}

MotorConfig parseMotor(const YAML::Node& n, const YAML::Node& fb, const Where& w) {
  if (!n.IsMap()) w.fail("expected a map");
  MotorConfig m;
  m.joint = required<std::string>(n, fb, w, "joint", "string");
  m.bus = required<std::string>(n, fb, w, "bus", "string");
  const int id = required<int>(n, fb, w, "can_id", "integer");
  if (id < 1 || id > 127) w.child("can_id").fail("must be in 1..127, got " + std::to_string(id));
  m.can_id = static_cast<std::uint32_t>(id);
  m.direction = optional<int>(n, fb, w, "direction", 1, "integer");
  if (m.direction != 1 && m.direction != -1) w.child("direction").fail("must be 1 or -1");
  m.offset = optional<double>(n, fb, w, "offset", 0.0, "number");
  m.gear_ratio = optional<double>(n, fb, w, "gear_ratio", 1.0, "number");
  positive(m.gear_ratio, w.child("gear_ratio"));
  m.torque_per_reply_unit = optional<double>(n, fb, w, "torque_per_reply_unit", 1.0, "number");
  m.damping_kd = optional<double>(n, fb, w, "damping_kd", 1.0, "number");
  if (m.damping_kd < 0.0) w.child("damping_kd").fail("must be >= 0");
  m.ranges = parseRanges(lookup(n, fb, "ranges"), w.child("ranges"));
  m.limits = parseLimits(lookup(n, fb, "limits"), w.child("limits"));
  return m;
}

SafetyConfig parseSafety(const YAML::Node& n, const Where& w) {
  SafetyConfig s;
  if (!n) return s;
  if (!n.IsMap()) w.fail("expected a map");
  const YAML::Node none;
  s.servo_dt = optional<double>(n, none, w, "servo_dt", s.servo_dt, "number");
  positive(s.servo_dt, w.child("servo_dt"));
  s.max_missed_replies = optional<int>(n, none, w, "max_missed_replies", 3, "integer");
  if (s.max_missed_replies < 1) w.child("max_missed_replies").fail("must be >= 1");
  s.command_timeout = optional<double>(n, none, w, "command_timeout", 0.05, "number");
  positive(s.command_timeout, w.child("command_timeout"));
  s.gain_ramp_time = optional<double>(n, none, w, "gain_ramp_time", 1.0, "number");
  if (s.gain_ramp_time < 0.0) w.child("gain_ramp_time").fail("must be >= 0");
  s.position_margin = optional<double>(n, none, w, "position_margin", 0.1, "number");
  s.fault_on_motor_error = optional<bool>(n, none, w, "fault_on_motor_error", true, "bool");
  return s;
}

BusConfig parseBus(const YAML::Node& n, const Where& w) {
  if (!n.IsMap()) w.fail("expected a map");
  const YAML::Node none;
  BusConfig b;
  b.name = required<std::string>(n, none, w, "name", "string");
  b.reply_can_id =
      static_cast<std::uint32_t>(optional<int>(n, none, w, "reply_can_id", 0, "integer"));
  b.reply_length = optional<int>(n, none, w, "reply_length", 8, "integer");
  if (b.reply_length != 6 && b.reply_length != 8) w.child("reply_length").fail("must be 6 or 8");
  return b;
}

YAML::Node nonEmptySequence(const YAML::Node& n, const Where& w) {
  if (!n) w.fail("missing");
  if (!n.IsSequence() || n.size() == 0) w.fail("expected a non-empty list");
  return n;
}

void crossCheck(const BridgeConfig& c, const Where& root) {
  std::set<std::string> buses, joints;
  std::set<std::pair<std::string, std::uint32_t>> ids;
  for (std::size_t i = 0; i < c.buses.size(); ++i) {
    if (!buses.insert(c.buses[i].name).second) {
      root.child("buses").index(i).child("name").fail("duplicate bus '" + c.buses[i].name + "'");
    }
  }
  for (std::size_t i = 0; i < c.motors.size(); ++i) {
    const MotorConfig& m = c.motors[i];
    const Where w = root.child("motors").index(i);
    if (!buses.count(m.bus)) w.child("bus").fail("unknown bus '" + m.bus + "'");
    if (!joints.insert(m.joint).second) w.child("joint").fail("duplicate joint '" + m.joint + "'");
    if (!ids.insert({m.bus, m.can_id}).second) {
      w.child("can_id").fail("duplicate id " + std::to_string(m.can_id) + " on bus " + m.bus);
    }
  }
}

}  // namespace

BridgeConfig parseBridgeConfig(const YAML::Node& root, const std::string& source) {
  const Where top{source, ""};
  if (!root.IsMap()) throw ConfigError(source + ": top level: expected a map");
  BridgeConfig c;
  c.source = source;
  c.safety = parseSafety(root["safety"], top.child("safety"));
  const YAML::Node buses = nonEmptySequence(root["buses"], top.child("buses"));
  for (std::size_t i = 0; i < buses.size(); ++i) {
    c.buses.push_back(parseBus(buses[i], top.child("buses").index(i)));
  }
  const YAML::Node defaults = root["motor_defaults"];
  const YAML::Node motors = nonEmptySequence(root["motors"], top.child("motors"));
  for (std::size_t i = 0; i < motors.size(); ++i) {
    c.motors.push_back(parseMotor(motors[i], defaults, top.child("motors").index(i)));
  }
  crossCheck(c, top);
  return c;
}

BridgeConfig loadBridgeConfig(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path + ": cannot open file");
  } catch (const YAML::ParserException& e) {
    throw ConfigError(path + ": line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  return parseBridgeConfig(root, path);
}

}  // namespace rpc::can
