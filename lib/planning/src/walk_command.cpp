#include "rpc/planning/walk_command.hpp"

#include <cstring>

namespace rpc::planning {
namespace {

struct CommandName {
  const char* name;
  WalkCommand cmd;
};
constexpr CommandName kCommands[] = {
    {"walk-forward", WalkCommand::Forward},   {"walk-backward", WalkCommand::Backward},
    {"strafe-left", WalkCommand::StrafeLeft}, {"strafe-right", WalkCommand::StrafeRight},
    {"turn-left", WalkCommand::TurnLeft},     {"turn-right", WalkCommand::TurnRight},
    {"step-in-place", WalkCommand::InPlace},  {"walk-velocity", WalkCommand::Velocity},
    {"walk-stop", WalkCommand::Stop},
};

}  // namespace

const char* to_string(WalkCommand c) {
  for (const CommandName& e : kCommands) {
    if (e.cmd == c) return e.name;
  }
  return "?";
}

bool parse_walk_command(const char* s, WalkCommand& out) {
  for (const CommandName& e : kCommands) {
    if (std::strcmp(s, e.name) == 0) {
      out = e.cmd;
      return true;
    }
  }
  return false;
}

}  // namespace rpc::planning
