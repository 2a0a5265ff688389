// Operator walking commands understood by FootstepGenerator.
#pragma once

namespace rpc::planning {

enum class WalkCommand {
  Forward,
  Backward,
  StrafeLeft,
  StrafeRight,
  TurnLeft,   ///< counter-clockwise seen from above (+yaw)
  TurnRight,  ///< clockwise (-yaw)
  InPlace,
};

/// "walk-forward", "walk-backward", "strafe-left", "strafe-right", "turn-left", "turn-right",
/// "step-in-place".
const char* to_string(WalkCommand c);
/// Parses those names; false when unknown.
bool parse_walk_command(const char* s, WalkCommand& out);

}  // namespace rpc::planning
