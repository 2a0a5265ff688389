// Turns validated Requests into the LCM messages the console and rpc_send
// publish, numbering them.
//
// One counter numbers every request of this factory: operator_command_t
// .command_id and task_gains_t.request_id take the next id, and every message's
// seq is the same id (ESTOP carries it in seq only). The first id comes from
// the constructor; `first_id_from_clock()` gives a per-run value (wall-clock
// milliseconds modulo 1e9) so two successive rpc_send runs never reuse an id
// and an old CONTROLLER_STATUS acknowledgement can't be mistaken for a new one.
// utime: the console is not on the robot's clock; messages carry the robot
// time of the newest tick the caller knows (0 when none, as in rpc_send).
#pragma once

#include <cstdint>
#include <string>

#include "rpc/estop_t.hpp"
#include "rpc/operator_command_t.hpp"
#include "rpc/operator_console/request.hpp"
#include "rpc/task_gains_t.hpp"
#include "rpc/teleop_target_t.hpp"

namespace rpc::operator_console {

/// One message ready to publish: only the member of `channel` is filled.
struct Outgoing {
  Channel channel = Channel::kOperator;
  int32_t id = 0;
  std::string text;  // Request::describe()
  rpc::operator_command_t op{};
  rpc::estop_t estop{};
  rpc::task_gains_t gains{};
  rpc::teleop_target_t teleop{};
};

class MessageFactory {
 public:
  /// `source` goes into operator_command_t.source and estop_t.source.
  MessageFactory(std::string source, int32_t first_id);

  Outgoing make(const Request& request, int64_t robot_utime = 0);
  int32_t next_id() const { return next_id_; }
  const std::string& source() const { return source_; }

  static int32_t first_id_from_clock();

 private:
  std::string source_;
  int32_t next_id_;
};

}  // namespace rpc::operator_console
