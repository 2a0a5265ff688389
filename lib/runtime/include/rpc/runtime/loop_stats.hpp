// Per-process loop statistics behind PROCESS_STATUS.
//
// Records the compute time of each tick into a fixed ring (the last
// `window` ticks), and counters for deadline misses, dropped and rejected
// messages and the last error. `fill()` computes p50/p99/max over the ring
// into a process_status_t.
// Real-time safety: `tick_begin/tick_end`, the counters and `set_error` never
// allocate (the error text goes into a fixed buffer). `fill()` does not
// allocate either (percentiles use a preallocated scratch copy) but writes
// std::string fields of the message, so call it outside the tick.
#pragma once

#include <cstdint>
#include <vector>

#include "rpc/process_status_t.hpp"

namespace rpc::runtime {

class LoopStats {
 public:
  explicit LoopStats(int window = 2000);

  void tick_begin();
  void tick_end();
  /// Adds a compute time measured elsewhere [us].
  void record_compute_us(double us);

  void add_deadline_misses(int64_t n) { deadline_misses_ += n; }
  void add_dropped(int64_t n) { dropped_ += n; }
  void add_rejected(int64_t n) { rejected_ += n; }
  void set_robot_tick(int64_t utime, int64_t seq) {
    robot_utime_ = utime;
    robot_seq_ = seq;
  }
  /// Records the last error (truncated to the buffer size).
  void set_error(const char* text);
  void set_state(int8_t state) { state_ = state; }

  int64_t ticks() const { return ticks_; }
  int64_t dropped() const { return dropped_; }
  int64_t rejected() const { return rejected_; }
  int64_t deadline_misses() const { return deadline_misses_; }
  const char* last_error() const { return error_; }

  /// Fills `msg` (name and pid are the caller's). Loop rate is computed from
  /// the ticks since the previous fill() over the elapsed monotonic time.
  void fill(process_status_t& msg);

 private:
  std::vector<double> ring_us_;
  std::vector<double> scratch_;
  int next_ = 0;
  int filled_ = 0;
  int64_t tick_start_ns_ = 0;
  int64_t ticks_ = 0;
  int64_t deadline_misses_ = 0;
  int64_t dropped_ = 0;
  int64_t rejected_ = 0;
  int64_t robot_utime_ = 0;
  int64_t robot_seq_ = 0;
  int8_t state_ = process_status_t::STATE_STARTING;
  int64_t last_fill_ns_ = 0;
  int64_t last_fill_ticks_ = 0;
  char error_[160] = {0};
};

}  // namespace rpc::runtime
