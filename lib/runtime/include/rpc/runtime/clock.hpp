// Clocks used by the process shells.
//
// `mono_us()` is CLOCK_MONOTONIC in microseconds: for measuring compute time,
// message age and pacing. It never decides control: control uses robot time
// (`utime` carried by the messages). `wall_us()` is CLOCK_REALTIME, only for
// PROCESS_STATUS timestamps read by humans and tools.
// Real-time safety: both are vDSO calls; no allocation, no blocking.
#pragma once

#include <cstdint>
#include <ctime>

namespace rpc::runtime {

inline int64_t to_us(const timespec& ts) {
  return static_cast<int64_t>(ts.tv_sec) * 1000000 + ts.tv_nsec / 1000;
}

inline int64_t mono_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

inline int64_t mono_us() { return mono_ns() / 1000; }

inline int64_t wall_us() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return to_us(ts);
}

}  // namespace rpc::runtime
