#include "rpc/hw_bridge/transports.hpp"

#include "rpc/can/can_socket.hpp"
#include "rpc/can/udp_can_transport.hpp"

namespace rpc::hw_bridge {

std::vector<std::unique_ptr<rpc::can::CanTransport>> make_transports(const HwBridgeConfig& cfg,
                                                                     Side side) {
  std::vector<std::unique_ptr<rpc::can::CanTransport>> out;
  const TransportConfig& t = cfg.transport;
  for (std::size_t i = 0; i < cfg.can.buses.size(); ++i) {
    const std::string& name = cfg.can.buses[i].name;
    if (t.kind == TransportKind::kSocketCan) {
      out.push_back(std::make_unique<rpc::can::CanSocket>(t.interfaces[i]));
      continue;
    }
    const bool bridge = side == Side::kBridge;
    const std::uint16_t local = bridge ? t.bridgePort(i) : t.motorPort(i);
    const std::uint16_t remote = bridge ? t.motorPort(i) : t.bridgePort(i);
    out.push_back(std::make_unique<rpc::can::UdpCanTransport>(name, local, remote, t.udp_host));
  }
  return out;
}

std::vector<rpc::can::CanTransport*> raw_pointers(
    const std::vector<std::unique_ptr<rpc::can::CanTransport>>& v) {
  std::vector<rpc::can::CanTransport*> out;
  for (const auto& p : v) out.push_back(p.get());
  return out;
}

}  // namespace rpc::hw_bridge
