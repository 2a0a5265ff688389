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

}  // namespace rpc::planning
