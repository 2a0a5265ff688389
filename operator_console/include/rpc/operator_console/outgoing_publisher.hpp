// Publishes one Outgoing message on its channel (OPERATOR, ESTOP or GAINS) on a Bus.
#pragma once

#include "rpc/operator_console/message_factory.hpp"
#include "rpc/bus/typed.hpp"

namespace rpc::operator_console {

inline void publish_outgoing(rpc::bus::Bus& bus, const Outgoing& out) {
  switch (out.channel) {
    case Channel::kOperator:
      rpc::bus::publish(bus, channel_name(out.channel), out.op);
      break;
    case Channel::kEstop:
      rpc::bus::publish(bus, channel_name(out.channel), out.estop);
      break;
    case Channel::kGains:
      rpc::bus::publish(bus, channel_name(out.channel), out.gains);
      break;
  }
}

}  // namespace rpc::operator_console
