// One entry of the contact schedule produced by DcmPlanner.
#pragma once

namespace rpc::planning {

enum class PhaseType {
  InitialTransfer,  ///< both feet in contact, weight moves onto the first stance foot
  DoubleSupport,    ///< both feet in contact between two swings (after a touchdown)
  LeftSwing,        ///< right foot in contact, left foot swinging
  RightSwing,       ///< left foot in contact, right foot swinging
  FinalSettle,      ///< both feet in contact, DCM at the final VRP, CoM converging
};

inline const char* to_string(PhaseType p) {
  switch (p) {
    case PhaseType::InitialTransfer:
      return "InitialTransfer";
    case PhaseType::DoubleSupport:
      return "DoubleSupport";
    case PhaseType::LeftSwing:
      return "LeftSwing";
    case PhaseType::RightSwing:
      return "RightSwing";
    case PhaseType::FinalSettle:
      return "FinalSettle";
  }
  return "Unknown";
}

struct ContactPhase {
  PhaseType type = PhaseType::InitialTransfer;
  double t_start = 0.0;   ///< s, same clock as DcmPlanner::plan's t_start
  double duration = 0.0;  ///< s
  int step_index =
      -1;  ///< footstep being swung (swing phases) or just landed (double support), else -1

  double t_end() const { return t_start + duration; }
  bool is_swing() const { return type == PhaseType::LeftSwing || type == PhaseType::RightSwing; }
};

}  // namespace rpc::planning
