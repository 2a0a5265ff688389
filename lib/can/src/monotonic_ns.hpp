// Internal: CLOCK_MONOTONIC in nanoseconds (allocation-free, async-signal-safe).
#pragma once

#include <cstdint>
#include <ctime>

namespace rpc::can::detail {

inline std::int64_t monotonicNs() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

}  // namespace rpc::can::detail
