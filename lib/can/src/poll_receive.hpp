// Internal: the receive-with-timeout loop shared by the file-descriptor
// transports (CanSocket, UdpCanTransport). `read_one()` drains one valid frame
// without blocking (returning false when none is queued); this waits on `fd`
// with ppoll until a frame is read or `timeout_us` has passed. Poll errors other
// than EINTR are counted in `rx_errors`.
// Real-time safety: no allocation; blocks only in ppoll, up to the timeout.
#pragma once

#include <poll.h>

#include <cerrno>
#include <cstdint>
#include <ctime>

#include "monotonic_ns.hpp"

namespace rpc::can::detail {

template <class ReadOne>
bool poll_receive(int fd, int timeout_us, std::uint64_t& rx_errors, ReadOne&& read_one) noexcept {
  if (read_one()) return true;
  if (timeout_us <= 0) return false;
  const std::int64_t deadline = monotonicNs() + static_cast<std::int64_t>(timeout_us) * 1000;
  for (;;) {
    const std::int64_t left = deadline - monotonicNs();
    if (left <= 0) return false;
    timespec ts{static_cast<time_t>(left / 1000000000LL), static_cast<long>(left % 1000000000LL)};
    pollfd p{fd, POLLIN, 0};
    const int r = ::ppoll(&p, 1, &ts, nullptr);
    if (r < 0 && errno != EINTR) {
      ++rx_errors;
      return false;
    }
    if (r > 0 && read_one()) return true;
  }
}

}  // namespace rpc::can::detail
