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
  Velocity,  ///< continuous walking at PlanRequest::velocity (walk-velocity)
  Stop,      ///< the closing step of a continuous walk: feet together (walk-stop)
};

/// "walk-forward", "walk-backward", "strafe-left", "strafe-right", "turn-left", "turn-right",
/// "step-in-place", "walk-velocity", "walk-stop".
const char* to_string(WalkCommand c);
/// Parses those names; false when unknown.
bool parse_walk_command(const char* s, WalkCommand& out);
/// True for the discrete commands (a fixed number of body increments), false for Velocity / Stop.
inline bool is_discrete(WalkCommand c) { return c != WalkCommand::Velocity && c != WalkCommand::Stop; }

}  // namespace rpc::planning
