// Builds the CAN transports of a hw config, one per bus in cfg.can.buses order.
//
//  - socketcan: a CanSocket on the bus's interface (throws with the kernel's reason when this host
//    has no SocketCAN; see lib/can/include/rpc/can/can_socket.hpp);
//  - udp: a UdpCanTransport. Side::kBridge binds bridgePort(i) and sends to motorPort(i);
//    Side::kMotors (the emulator) the reverse. Same 16-byte can_frame structs as SocketCAN.
// Configure time only (allocates, may throw rpc::can::CanError).
#pragma once

#include <memory>
#include <vector>

#include "rpc/can/can_transport.hpp"
#include "rpc/hw_bridge/hw_config.hpp"

namespace rpc::hw_bridge {

enum class Side { kBridge, kMotors };

std::vector<std::unique_ptr<rpc::can::CanTransport>> make_transports(const HwBridgeConfig& cfg,
                                                                     Side side);

/// Borrowed raw pointers in the same order (what MotorBus takes).
std::vector<rpc::can::CanTransport*> raw_pointers(
    const std::vector<std::unique_ptr<rpc::can::CanTransport>>& v);

}  // namespace rpc::hw_bridge
