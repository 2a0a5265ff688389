// A validated operator request: what CommandParser produces and
// MessageFactory turns into one LCM message. Plain data, no LCM.
#pragma once

#include <string>
#include <vector>

#include "rpc/operator_console/command_table.hpp"

namespace rpc::operator_console {

struct Request {
  Channel channel = Channel::kOperator;
  std::string command;         // table name, or "set" for GAINS
  std::vector<double> values;  // OPERATOR payload, or the gain values
  bool estop_engaged = false;  // ESTOP
  bool needs_confirmation = false;
  std::string task;          // GAINS: task name
  std::string field;         // GAINS: kp, kd or weight
  double ramp_time_s = 0.0;  // GAINS
  std::string frame;         // TELEOP: the hand (frame or name)
  std::string reference;     // TELEOP: world or torso
  double pos[3] = {0, 0, 0};  // TELEOP [m], in `reference`
  bool has_rpy = false;       // TELEOP: orientation given (else the hand keeps its target's)
  double rpy[3] = {0, 0, 0};  // TELEOP [rad]: roll, pitch, yaw (R = Rz(yaw) Ry(pitch) Rx(roll))
  double duration_s = -1.0;   // TELEOP: < 0: the controller's default, 0: immediate

  /// Canonical text: "walk-forward", "set com.kp 40 40 40 ramp 0.5".
  std::string describe() const;
};

/// Outcome of parsing one line: ok with a request, or refused with a reason.
struct ParseResult {
  bool ok = false;
  Request request;
  std::string error;  // set when !ok; names the offending token
};

}  // namespace rpc::operator_console
