// User-space CAN transport for hosts without SocketCAN: every CAN frame is one 16-byte UDP
// datagram laid out exactly like Linux `struct can_frame` on a little-endian host:
//   bytes 0..3  can_id (little-endian u32, incl. CAN_EFF/RTR/ERR flag bits)
//   byte  4     dlc (0..8)          bytes 5..7  zero
//   bytes 8..15 data[0..7] (bytes beyond dlc are zero)
// Datagrams of any other size, or with dlc > 8, are counted as rx_malformed and discarded.
//
// Topology: point-to-point. The transport binds `local_port` on `host` (0 = ephemeral, see
// localPort()) and sends to `remote_port` on `host`. The bridge and the emulator (or a gateway to
// a real bus) each own one end. Unlike a CAN bus, UDP can reorder or drop under overload; both
// show up in the bridge statistics (missed replies) rather than silently.
// Filters are applied in software with SocketCAN semantics.
// Real-time safety: send()/receive() are allocation-free system calls.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rpc/can/can_transport.hpp"

namespace rpc::can {

class UdpCanTransport final : public CanTransport {
 public:
  /// Throws CanError if the socket cannot be created or bound.
  UdpCanTransport(std::string name, std::uint16_t local_port, std::uint16_t remote_port,
                  const std::string& host = "127.0.0.1");
  ~UdpCanTransport() override;
  UdpCanTransport(const UdpCanTransport&) = delete;
  UdpCanTransport& operator=(const UdpCanTransport&) = delete;

  bool send(const can_frame& frame) noexcept override;
  bool receive(can_frame& frame, int timeout_us) noexcept override;
  void setFilters(const std::vector<can_filter>& filters) override { filters_ = filters; }
  int pollFd() const noexcept override { return fd_; }
  const TransportStats& stats() const noexcept override { return stats_; }
  const std::string& name() const noexcept override { return name_; }

  /// Port actually bound (useful with local_port = 0).
  std::uint16_t localPort() const noexcept { return local_port_; }
  /// Changes the destination port (configure time).
  void setRemotePort(std::uint16_t port) noexcept;

  static constexpr std::size_t kWireSize = 16;
  /// Wire encoding helpers (exposed for tests and gateways).
  static void encode(const can_frame& frame, std::uint8_t (&wire)[kWireSize]) noexcept;
  static bool decode(const std::uint8_t* wire, std::size_t size, can_frame& frame) noexcept;

 private:
  bool readOne(can_frame& frame) noexcept;

  std::string name_;
  int fd_ = -1;
  std::uint16_t local_port_ = 0;
  std::uint32_t host_be_ = 0;
  std::uint16_t remote_port_ = 0;
  std::vector<can_filter> filters_;
  TransportStats stats_;
};

}  // namespace rpc::can
