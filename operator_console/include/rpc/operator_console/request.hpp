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
