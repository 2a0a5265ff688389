// Per-process loop statistics behind PROCESS_STATUS.
//
// Records the compute time of each tick into a fixed ring (the last
// `window` ticks), and counters for deadline misses, dropped and rejected
// messages and the last error. `fill()` computes p50/p99/max over the ring
// into a ProcessStats (plain data; the node's StatusReporter turns it into
// a PROCESS_STATUS).
// Real-time safety: `tick_begin/tick_end`, the counters and `set_error` never
// allocate (the error text goes into a fixed buffer); `fill()` neither
// (percentiles use a preallocated scratch copy); call it outside the tick.
#pragma once

#include <cstdint>
#include <vector>

#include <string>

namespace rpc::runtime {

/// Process state as PROCESS_STATUS reports it.
enum class ProcessState : int8_t { kStarting = 0, kRunning = 1, kDegraded = 2, kFault = 3, kStopping = 4 };

struct ProcessStats {
  int64_t utime = 0, seq = 0;  ///< newest robot tick processed
  ProcessState state = ProcessState::kStarting;
  double loop_rate_hz = 0.0, compute_p50_us = 0.0, compute_p99_us = 0.0, compute_max_us = 0.0;
  int64_t ticks = 0, deadline_misses = 0, dropped = 0, rejected = 0;
  const char* last_error = "";  ///< valid until the next set_error()
};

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
  void set_state(ProcessState state) { state_ = state; }
  ProcessState state() const { return state_; }

  int64_t ticks() const { return ticks_; }
  int64_t dropped() const { return dropped_; }
  int64_t rejected() const { return rejected_; }
  int64_t deadline_misses() const { return deadline_misses_; }
  const char* last_error() const { return error_; }

  /// Fills `msg` (name and pid are the caller's). Loop rate is computed from
  /// the ticks since the previous fill() over the elapsed monotonic time.
  void fill(ProcessStats& out);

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
  ProcessState state_ = ProcessState::kStarting;
  int64_t last_fill_ns_ = 0;
  int64_t last_fill_ticks_ = 0;
  char error_[160] = {0};
};

}  // namespace rpc::runtime
