// Matching a sent message with its acknowledgement.
//
//   OPERATOR: CONTROLLER_STATUS.last_operator_id == command_id;
//             accepted/refused from last_operator_accepted, reason from
//             last_operator_reason.
//   GAINS:    CONTROLLER_STATUS.last_gains_request_id == request_id;
//             ok from last_gains_ok, text from last_gains_reply.
//   ESTOP:    no controller ack: a bridge acknowledges by its SENSORS
//             bridge_mode (MODE_ESTOP after engage, anything else after release).
// Pure functions; the caller feeds status seen *after* publishing.
#pragma once

#include <cstdint>
#include <string>

#include "rpc/controller_status_t.hpp"
#include "rpc/operator_console/message_factory.hpp"

namespace rpc::operator_console {

enum class AckState { kPending, kAccepted, kRefused };

struct Ack {
  AckState state = AckState::kPending;
  std::string text;  // reason / gains reply / bridge mode
};

/// For OPERATOR and GAINS messages (ESTOP: always pending here).
Ack match_controller_ack(const Outgoing& sent, const rpc::controller_status_t& status);
/// For ESTOP messages (other channels: always pending here).
Ack match_bridge_ack(const Outgoing& sent, int8_t bridge_mode);
/// "NORMAL", "DAMPING", "E-STOP", "FIXTURE", "FAULT" or "mode N".
std::string bridge_mode_name(int8_t bridge_mode);

}  // namespace rpc::operator_console
