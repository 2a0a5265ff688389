#include "rpc/can/can_socket.hpp"

#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>

#include "poll_receive.hpp"
#include "rpc/can/can_error.hpp"

namespace rpc::can {
namespace {

std::string errnoText(int err) {
  return std::string(std::strerror(err)) + " (errno " + std::to_string(err) + ")";
}

}  // namespace

CanSocket::CanSocket(const std::string& interface_name) : name_(interface_name) {
  const std::string who = "CanSocket(" + interface_name + "): ";
  if (interface_name.empty() || interface_name.size() >= IFNAMSIZ) {
    throw CanError(who + "invalid interface name");
  }
  fd_ = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd_ < 0) {
    const int err = errno;
    if (err == EAFNOSUPPORT) {
      throw CanError(who + "socket(PF_CAN, SOCK_RAW, CAN_RAW) failed: " + errnoText(err) +
                     ": this kernel has no SocketCAN support (load modules can, can-raw, and "
                     "vcan/your driver), or use the user-space UdpCanTransport");
    }
    throw CanError(who + "socket(PF_CAN) failed: " + errnoText(err));
  }
  const unsigned index = if_nametoindex(interface_name.c_str());
  if (index == 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    throw CanError(who + "no such interface: " + errnoText(err) +
                   " (create it, e.g. 'ip link add dev vcan0 type vcan; ip link set up vcan0')");
  }
  const can_err_mask_t err_mask = CAN_ERR_MASK;
  ::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof(err_mask));
  const int one = 1;
  ::setsockopt(fd_, SOL_SOCKET, SO_RXQ_OVFL, &one, sizeof(one));
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(index);
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    throw CanError(who + "bind failed: " + errnoText(err));
  }
}

CanSocket::~CanSocket() {
  if (fd_ >= 0) ::close(fd_);
}

bool CanSocket::send(const can_frame& frame) noexcept {
  const ssize_t n = ::send(fd_, &frame, sizeof(frame), MSG_DONTWAIT);
  if (n == static_cast<ssize_t>(sizeof(frame))) {
    ++stats_.tx_frames;
    return true;
  }
  if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS)) {
    ++stats_.tx_dropped;
  } else {
    ++stats_.tx_errors;
  }
  return false;
}

bool CanSocket::readOne(can_frame& frame) noexcept {
  for (;;) {
    alignas(cmsghdr) char control[CMSG_SPACE(sizeof(std::uint32_t))];
    iovec iov{&frame, sizeof(frame)};
    msghdr msg{};
    msg.msg_iov = &iov;
    msg.msg_iovlen = 1;
    msg.msg_control = control;
    msg.msg_controllen = sizeof(control);
    const ssize_t n = ::recvmsg(fd_, &msg, MSG_DONTWAIT);
    if (n < 0) {
      if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) ++stats_.rx_errors;
      return false;
    }
    for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
      if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_RXQ_OVFL) {
        std::uint32_t dropped = 0;
        std::memcpy(&dropped, CMSG_DATA(c), sizeof(dropped));
        stats_.rx_dropped = dropped;
      }
    }
    if (n != static_cast<ssize_t>(sizeof(frame)) || frame.can_dlc > CAN_MAX_DLEN) {
      ++stats_.rx_malformed;
      continue;
    }
    if (frame.can_id & CAN_ERR_FLAG) {
      ++stats_.error_frames;
      last_error_class_ = frame.can_id & CAN_ERR_MASK;
      continue;
    }
    ++stats_.rx_frames;
    return true;
  }
}

bool CanSocket::receive(can_frame& frame, int timeout_us) noexcept {
  return detail::poll_receive(fd_, timeout_us, stats_.rx_errors, [&] { return readOne(frame); });
}

void CanSocket::setFilters(const std::vector<can_filter>& filters) {
  // An empty list means "pass everything": install the single catch-all filter instead.
  const can_filter all{0, 0};
  const void* data = filters.empty() ? static_cast<const void*>(&all) : filters.data();
  const std::size_t count = filters.empty() ? 1 : filters.size();
  const socklen_t len = static_cast<socklen_t>(count * sizeof(can_filter));
  if (::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, data, len) != 0) {
    throw CanError("CanSocket(" + name_ +
                   "): setsockopt(CAN_RAW_FILTER) failed: " + errnoText(errno));
  }
}

bool CanSocket::kernelSupportsCan() noexcept {
  const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) return false;
  ::close(fd);
  return true;
}

}  // namespace rpc::can
