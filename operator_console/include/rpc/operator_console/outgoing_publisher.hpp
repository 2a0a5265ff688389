// Publishes one Outgoing message on its channel (OPERATOR, ESTOP or GAINS)
// through the process shell's LcmNode.
#pragma once

#include "rpc/operator_console/message_factory.hpp"
#include "rpc/runtime/lcm_node.hpp"

namespace rpc::operator_console {

inline void publish_outgoing(rpc::runtime::LcmNode& node, const Outgoing& out) {
  switch (out.channel) {
    case Channel::kOperator:
      node.publish(channel_name(out.channel), out.op);
      break;
    case Channel::kEstop:
      node.publish(channel_name(out.channel), out.estop);
      break;
    case Channel::kGains:
      node.publish(channel_name(out.channel), out.gains);
      break;
  }
}

}  // namespace rpc::operator_console
