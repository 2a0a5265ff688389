#include "rpc/operator_console/ack.hpp"

#include "rpc/sensors_t.hpp"

namespace rpc::operator_console {

Ack match_controller_ack(const Outgoing& sent, const rpc::controller_status_t& s) {
  Ack a;
  if (sent.channel == Channel::kOperator && s.last_operator_id == sent.id) {
    a.state = s.last_operator_accepted ? AckState::kAccepted : AckState::kRefused;
    a.text = s.last_operator_reason;
  } else if (sent.channel == Channel::kTeleop && s.last_teleop_seq == sent.id) {
    a.state = s.last_teleop_accepted ? AckState::kAccepted : AckState::kRefused;
    a.text = s.last_teleop_reason;
  } else if (sent.channel == Channel::kGains && s.last_gains_request_id == sent.id) {
    a.state = s.last_gains_ok ? AckState::kAccepted : AckState::kRefused;
    a.text = s.last_gains_reply;
  }
  return a;
}

Ack match_bridge_ack(const Outgoing& sent, int8_t mode) {
  Ack a;
  if (sent.channel != Channel::kEstop) return a;
  const bool estop = mode == rpc::sensors_t::MODE_ESTOP;
  if (estop == sent.estop.engaged) {
    a.state = AckState::kAccepted;
    a.text = "bridge mode " + bridge_mode_name(mode);
  }
  return a;
}

std::string bridge_mode_name(int8_t mode) {
  switch (mode) {
    case rpc::sensors_t::MODE_NORMAL:
      return "NORMAL";
    case rpc::sensors_t::MODE_DAMPING:
      return "DAMPING";
    case rpc::sensors_t::MODE_ESTOP:
      return "E-STOP";
    case rpc::sensors_t::MODE_FIXTURE:
      return "FIXTURE";
    case rpc::sensors_t::MODE_FAULT:
      return "FAULT";
    case rpc::sensors_t::MODE_HOLD:
      return "HOLD";
    default:
      return "mode " + std::to_string(mode);
  }
}

}  // namespace rpc::operator_console
