// Parses one operator line into a Request, or refuses it with the reason.
//
// Grammar (tokens separated by blanks):
//   <command>                                  a CommandTable name, no arguments
//   set <task>.<field> <v1> [v2 ...] [ramp <seconds>]
//       task  : [A-Za-z0-9_]+ (and one of gains.tasks when that list is set)
//       field : kp | kd | weight
//       values: 1 .. gains.max_values finite numbers, each inside the
//               configured [min, max] of the field
//       ramp  : optional, last, 0 .. gains.max_ramp_time seconds (default 0)
//   hand <frame> <world|torso> <x> <y> <z> [<roll> <pitch> <yaw>] [<duration>]
//       a TELEOP hand target (metres, radians, seconds; 3, 4, 6 or 7 numbers); without the
//       angles the hand keeps its current target orientation; duration 0: immediate, absent:
//       the controller's default; 0 .. 60 s
//   mpc-velocity <vx> <vy> <yaw_rate>
//       the MPC's velocity target (OPERATOR mpc-velocity; the controller clamps to its limits)
//   walk-velocity <vx> <vy> <yaw_rate>
//       continuous DCM walking: starts from Balance or changes the velocity while walking
//       (OPERATOR walk-velocity; clamped to walking.max_velocity; walk-stop ends it)
//   posture <name>
//       OPERATOR posture-<name>: the controller's manipulation.postures.<name> (name: [A-Za-z0-9_]+;
//       the controller refuses a name it does not have)
// Refusals (ok = false, nothing to publish): empty line, unknown command,
// arguments after a table command, missing/malformed target, empty or invalid
// task name, task not configured, unknown field, no values, non-numeric or
// non-finite value, value out of bounds, too many values, ramp without
// seconds, bad ramp value, ramp out of range, tokens after the ramp.
// Pure function of the line: no state, no I/O.
#pragma once

#include <string>
#include <vector>

#include "rpc/operator_console/command_table.hpp"
#include "rpc/operator_console/console_config.hpp"
#include "rpc/operator_console/request.hpp"

namespace rpc::operator_console {

class CommandParser {
 public:
  /// Keeps references: `table` and `limits` must outlive the parser.
  CommandParser(const CommandTable& table, const GainsLimits& limits);

  ParseResult parse(const std::string& line) const;
  /// The arguments of a command line (argv after the program), joined.
  ParseResult parse_args(const std::vector<std::string>& args) const;

  static std::vector<std::string> tokenize(const std::string& line);

 private:
  ParseResult parse_gains(const std::vector<std::string>& tokens) const;
  ParseResult parse_hand(const std::vector<std::string>& tokens) const;
  ParseResult parse_velocity(const std::vector<std::string>& tokens) const;
  bool parse_target(const std::string& target, Request& r, std::string& error) const;
  bool parse_values(const std::vector<std::string>& tokens, Request& r, std::string& error) const;
  const FieldBounds& bounds(const std::string& field) const;

  const CommandTable& table_;
  const GainsLimits& limits_;
};

}  // namespace rpc::operator_console
