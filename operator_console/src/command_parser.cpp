#include "rpc/operator_console/command_parser.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace rpc::operator_console {
namespace {

const char* kUsage = "set <task>.<kp|kd|weight> <v1> [v2 ...] [ramp <seconds>]";

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

/// Whole-token number; false for trailing garbage or empty text.
bool to_number(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end != nullptr && *end == '\0';
}

ParseResult refuse(std::string why) {
  ParseResult r;
  r.ok = false;
  r.error = std::move(why);
  return r;
}

bool valid_task_name(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

}  // namespace

CommandParser::CommandParser(const CommandTable& table, const GainsLimits& limits)
    : table_(table), limits_(limits) {}

std::vector<std::string> CommandParser::tokenize(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  std::string tok;
  while (in >> tok) out.push_back(tok);
  return out;
}

ParseResult CommandParser::parse(const std::string& line) const {
  return parse_args(tokenize(line));
}

ParseResult CommandParser::parse_args(const std::vector<std::string>& args) const {
  std::vector<std::string> tokens;
  for (const auto& a : args) {
    for (auto& t : tokenize(a)) tokens.push_back(std::move(t));
  }
  if (tokens.empty()) return refuse("empty command");
  if (tokens[0] == "set") return parse_gains(tokens);
  if (tokens[0] == "hand") return parse_hand(tokens);
  if (tokens[0] == "mpc-velocity" || tokens[0] == "walk-velocity") return parse_velocity(tokens);
  if (tokens[0] == "posture") {
    if (tokens.size() != 2) return refuse("posture: usage: posture <name> (manipulation.postures of the controller)");
    if (!valid_task_name(tokens[1])) return refuse("posture: name '" + tokens[1] + "' must be letters, digits or _");
    ParseResult r;
    r.ok = true;
    r.request.channel = Channel::kOperator;
    r.request.command = "posture-" + tokens[1];
    return r;
  }
  const CommandSpec* spec = table_.find(tokens[0]);
  if (spec == nullptr)
    return refuse("unknown command '" + tokens[0] + "' (see the help, or rpc_send --list)");
  if (tokens.size() > 1)
    return refuse("'" + spec->name + "' takes no arguments (got '" + tokens[1] + "')");
  ParseResult r;
  r.ok = true;
  r.request.channel = spec->channel;
  r.request.command = spec->name;
  r.request.values = spec->values;
  r.request.estop_engaged = spec->estop_engaged;
  r.request.needs_confirmation = spec->needs_confirmation;
  return r;
}

ParseResult CommandParser::parse_gains(const std::vector<std::string>& tokens) const {
  if (tokens.size() < 2) return refuse(std::string("set: missing target; usage: ") + kUsage);
  ParseResult r;
  r.request.channel = Channel::kGains;
  r.request.command = "set";
  std::string error;
  if (!parse_target(tokens[1], r.request, error)) return refuse("set: " + error);
  const std::string where = "set " + tokens[1] + ": ";
  if (!parse_values({tokens.begin() + 2, tokens.end()}, r.request, error))
    return refuse(where + error);
  r.ok = true;
  return r;
}

ParseResult CommandParser::parse_hand(const std::vector<std::string>& tokens) const {
  static const char* usage = "hand <frame> <world|torso> <x> <y> <z> [<roll> <pitch> <yaw>] [<duration>]";
  if (tokens.size() < 6) return refuse(std::string("hand: usage: ") + usage);
  ParseResult r;
  Request& q = r.request;
  q.channel = Channel::kTeleop;
  q.command = "hand";
  q.frame = tokens[1];
  q.reference = tokens[2];
  if (q.reference != "world" && q.reference != "torso")
    return refuse("hand: reference '" + q.reference + "' must be world or torso");
  std::vector<double> v;
  for (std::size_t i = 3; i < tokens.size(); ++i) {
    double x = 0.0;
    if (!to_number(tokens[i], x) || !std::isfinite(x)) return refuse("hand: '" + tokens[i] + "' is not a finite number");
    v.push_back(x);
  }
  if (v.size() != 3 && v.size() != 4 && v.size() != 6 && v.size() != 7)
    return refuse("hand: " + std::to_string(v.size()) + " numbers; usage: " + usage);
  for (int k = 0; k < 3; ++k) q.pos[k] = v[static_cast<std::size_t>(k)];
  if (v.size() >= 6) {
    q.has_rpy = true;
    for (int k = 0; k < 3; ++k) q.rpy[k] = v[static_cast<std::size_t>(3 + k)];
  }
  if (v.size() == 4 || v.size() == 7) {
    q.duration_s = v.back();
    if (q.duration_s < 0.0 || q.duration_s > 60.0) return refuse("hand: duration " + tokens.back() + " s is outside [0, 60]");
  }
  r.ok = true;
  return r;
}

ParseResult CommandParser::parse_velocity(const std::vector<std::string>& tokens) const {
  const std::string& c = tokens[0];  // mpc-velocity or walk-velocity
  if (tokens.size() == 1) return refuse(c + ": usage: " + c + " <vx> <vy> <yaw_rate>");
  if (tokens.size() != 4) return refuse(c + ": 3 numbers (vx [m/s], vy [m/s], yaw rate [rad/s])");
  ParseResult r;
  r.request.channel = Channel::kOperator;
  r.request.command = c;
  for (std::size_t i = 1; i < 4; ++i) {
    double x = 0.0;
    if (!to_number(tokens[i], x) || !std::isfinite(x)) return refuse(c + ": '" + tokens[i] + "' is not a finite number");
    r.request.values.push_back(x);
  }
  r.ok = true;
  return r;
}

bool CommandParser::parse_target(const std::string& target, Request& r, std::string& error) const {
  const auto dot = target.rfind('.');
  if (dot == std::string::npos) {
    error = "'" + target + "' is not <task>.<kp|kd|weight>";
    return false;
  }
  r.task = target.substr(0, dot);
  r.field = target.substr(dot + 1);
  if (r.task.empty()) {
    error = "empty task name in '" + target + "'";
    return false;
  }
  if (!valid_task_name(r.task)) {
    error = "task name '" + r.task + "' must be letters, digits or _";
    return false;
  }
  if (!limits_.tasks.empty()) {
    bool known = false;
    std::string list;
    for (const auto& t : limits_.tasks) {
      known = known || t == r.task;
      list += (list.empty() ? "" : ", ") + t;
    }
    if (!known) {
      error = "unknown task '" + r.task + "' (configured: " + list + ")";
      return false;
    }
  }
  if (r.field != "kp" && r.field != "kd" && r.field != "weight") {
    error = "unknown field '" + r.field + "' (expected kp, kd or weight)";
    return false;
  }
  return true;
}

bool CommandParser::parse_values(const std::vector<std::string>& tokens, Request& r,
                                 std::string& error) const {
  std::size_t i = 0;
  for (; i < tokens.size() && tokens[i] != "ramp"; ++i) {
    double v = 0.0;
    if (!to_number(tokens[i], v)) {
      error = "'" + tokens[i] + "' is not a number";
      return false;
    }
    if (!std::isfinite(v)) {
      error = "'" + tokens[i] + "' is not a finite number";
      return false;
    }
    const FieldBounds& b = bounds(r.field);
    if (!b.contains(v)) {
      error = tokens[i] + " is outside [" + fmt(b.min) + ", " + fmt(b.max) +
              "] (console.yaml gains." + r.field + ")";
      return false;
    }
    r.values.push_back(v);
  }
  if (r.values.empty()) {
    error = std::string("no values; usage: ") + kUsage;
    return false;
  }
  if (static_cast<int>(r.values.size()) > limits_.max_values) {
    error = std::to_string(r.values.size()) + " values, at most " +
            std::to_string(limits_.max_values) + " (console.yaml gains.max_values)";
    return false;
  }
  if (i == tokens.size()) return true;
  if (i + 1 >= tokens.size()) {
    error = "ramp needs <seconds>";
    return false;
  }
  const std::string& ramp = tokens[i + 1];
  if (!to_number(ramp, r.ramp_time_s) || !std::isfinite(r.ramp_time_s)) {
    error = "ramp '" + ramp + "' is not a number";
    return false;
  }
  if (r.ramp_time_s < 0.0 || r.ramp_time_s > limits_.max_ramp_time_s) {
    error = "ramp " + ramp + " s is outside [0, " + fmt(limits_.max_ramp_time_s) +
            "] (console.yaml gains.max_ramp_time)";
    return false;
  }
  if (i + 2 < tokens.size()) {
    error = "unexpected '" + tokens[i + 2] + "' after ramp <seconds>";
    return false;
  }
  return true;
}

const FieldBounds& CommandParser::bounds(const std::string& field) const {
  if (field == "kp") return limits_.kp;
  if (field == "kd") return limits_.kd;
  return limits_.weight;
}

}  // namespace rpc::operator_console
