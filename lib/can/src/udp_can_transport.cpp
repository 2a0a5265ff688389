#include "rpc/can/udp_can_transport.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>

#include "poll_receive.hpp"
#include "rpc/can/can_error.hpp"

namespace rpc::can {

UdpCanTransport::UdpCanTransport(std::string name, std::uint16_t local_port,
                                 std::uint16_t remote_port, const std::string& host)
    : name_(std::move(name)), remote_port_(remote_port) {
  const std::string who = "UdpCanTransport(" + name_ + "): ";
  in_addr a{};
  if (::inet_pton(AF_INET, host.c_str(), &a) != 1) throw CanError(who + "bad host '" + host + "'");
  host_be_ = a.s_addr;
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw CanError(who + "socket failed: " + std::strerror(errno));
  const int buf = 1 << 20;
  ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &buf, sizeof(buf));
  ::setsockopt(fd_, SOL_SOCKET, SO_SNDBUF, &buf, sizeof(buf));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = host_be_;
  addr.sin_port = htons(local_port);
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0) {
    const int err = errno;
    ::close(fd_);
    throw CanError(who + "bind to port " + std::to_string(local_port) +
                   " failed: " + std::strerror(err));
  }
  socklen_t len = sizeof(addr);
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len);
  local_port_ = ntohs(addr.sin_port);
}

UdpCanTransport::~UdpCanTransport() {
  if (fd_ >= 0) ::close(fd_);
}

void UdpCanTransport::setRemotePort(std::uint16_t port) noexcept { remote_port_ = port; }

void UdpCanTransport::encode(const can_frame& frame, std::uint8_t (&wire)[kWireSize]) noexcept {
  std::memset(wire, 0, kWireSize);
  for (int i = 0; i < 4; ++i) wire[i] = static_cast<std::uint8_t>(frame.can_id >> (8 * i));
  const std::uint8_t dlc = frame.can_dlc > CAN_MAX_DLEN ? CAN_MAX_DLEN : frame.can_dlc;
  wire[4] = dlc;
  std::memcpy(wire + 8, frame.data, dlc);
}

bool UdpCanTransport::decode(const std::uint8_t* wire, std::size_t size,
                             can_frame& frame) noexcept {
  if (size != kWireSize || wire[4] > CAN_MAX_DLEN) return false;
  std::memset(&frame, 0, sizeof(frame));
  for (int i = 0; i < 4; ++i) frame.can_id |= static_cast<canid_t>(wire[i]) << (8 * i);
  frame.can_dlc = wire[4];
  std::memcpy(frame.data, wire + 8, frame.can_dlc);
  return true;
}

bool UdpCanTransport::send(const can_frame& frame) noexcept {
  std::uint8_t wire[kWireSize];
  encode(frame, wire);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_addr.s_addr = host_be_;
  to.sin_port = htons(remote_port_);
  const ssize_t n =
      ::sendto(fd_, wire, kWireSize, MSG_DONTWAIT, reinterpret_cast<sockaddr*>(&to), sizeof(to));
  if (n == static_cast<ssize_t>(kWireSize)) {
    ++stats_.tx_frames;
    return true;
  }
  if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS)) {
    ++stats_.tx_dropped;
  } else {
    ++stats_.tx_errors;  // includes ECONNREFUSED when the peer is not (yet) bound
  }
  return false;
}

bool UdpCanTransport::readOne(can_frame& frame) noexcept {
  for (;;) {
    std::uint8_t wire[kWireSize + 1];
    const ssize_t n = ::recv(fd_, wire, sizeof(wire), MSG_DONTWAIT);
    if (n < 0) {
      if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR && errno != ECONNREFUSED) {
        ++stats_.rx_errors;
      }
      return false;
    }
    if (!decode(wire, static_cast<std::size_t>(n), frame)) {
      ++stats_.rx_malformed;
      continue;
    }
    if (frame.can_id & CAN_ERR_FLAG) {
      ++stats_.error_frames;
      continue;
    }
    if (!passesFilters(filters_, frame.can_id)) {
      ++stats_.rx_filtered;
      continue;
    }
    ++stats_.rx_frames;
    return true;
  }
}

bool UdpCanTransport::receive(can_frame& frame, int timeout_us) noexcept {
  return detail::poll_receive(fd_, timeout_us, stats_.rx_errors, [&] { return readOne(frame); });
}

}  // namespace rpc::can
