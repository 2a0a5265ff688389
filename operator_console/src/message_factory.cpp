#include "rpc/operator_console/message_factory.hpp"

#include "rpc/runtime/clock.hpp"

namespace rpc::operator_console {

MessageFactory::MessageFactory(std::string source, int32_t first_id)
    : source_(std::move(source)), next_id_(first_id) {}

int32_t MessageFactory::first_id_from_clock() {
  return static_cast<int32_t>((rpc::runtime::wall_us() / 1000) % 1000000000) + 1;
}

Outgoing MessageFactory::make(const Request& r, int64_t robot_utime) {
  Outgoing out;
  out.channel = r.channel;
  out.id = next_id_++;
  out.text = r.describe();
  switch (r.channel) {
    case Channel::kOperator:
      out.op.utime = robot_utime;
      out.op.seq = out.id;
      out.op.command_id = out.id;
      out.op.command = r.command;
      out.op.source = source_;
      out.op.num_values = static_cast<int16_t>(r.values.size());
      out.op.values = r.values;
      break;
    case Channel::kEstop:
      out.estop.utime = robot_utime;
      out.estop.seq = out.id;
      out.estop.engaged = r.estop_engaged;
      out.estop.source = source_;
      break;
    case Channel::kGains:
      out.gains.utime = robot_utime;
      out.gains.seq = out.id;
      out.gains.request_id = out.id;
      out.gains.task = r.task;
      out.gains.field = r.field;
      out.gains.num_values = static_cast<int16_t>(r.values.size());
      out.gains.values = r.values;
      out.gains.ramp_time = r.ramp_time_s;
      break;
  }
  return out;
}

}  // namespace rpc::operator_console
