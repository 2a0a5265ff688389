// Fixed-rate loop on absolute deadlines.
//
// Deadlines are t0 + k * period on CLOCK_MONOTONIC, slept to with
// clock_nanosleep(TIMER_ABSTIME): the period never drifts with the compute
// time of a tick. When a tick overruns its deadline it is counted as a miss;
// after more than `max_lag_periods` of lag the schedule is re-anchored to now
// (no burst of catch-up ticks).
// Real-time safety: wait() performs no allocation; it blocks only in
// clock_nanosleep, which is the point (or, with WaitMode::kSpin, spins on the clock to the
// deadline without a system call: spin_wait.hpp, only on a pinned CPU).
#pragma once

#include <cstdint>
#include <string>

#include "rpc/runtime/spin_wait.hpp"

namespace rpc::runtime {

class RateLoop {
 public:
  explicit RateLoop(double period_s, int max_lag_periods = 5, WaitMode mode = WaitMode::kSleep);

  /// Anchors the schedule at the current time (first deadline = now + period).
  void start();
  /// Sleeps (or spins) until the next deadline. Returns false when the deadline had already
  /// passed (a miss).
  bool wait();

  double period_s() const { return static_cast<double>(period_ns_) * 1e-9; }
  int64_t misses() const { return misses_; }
  int64_t ticks() const { return ticks_; }
  /// Deadline of the upcoming tick, CLOCK_MONOTONIC [ns].
  int64_t next_deadline_ns() const { return next_ns_; }

 private:
  int64_t period_ns_;
  int max_lag_periods_;
  WaitMode mode_;
  int64_t next_ns_ = 0;
  int64_t misses_ = 0;
  int64_t ticks_ = 0;
};

/// Tries SCHED_FIFO at `priority` and mlockall(MCL_CURRENT | MCL_FUTURE).
/// Logs exactly one line saying what was obtained (or why not). Returns true
/// when both succeeded. Never fails the process: without privileges the loop
/// still runs, only with weaker timing guarantees. RPC_NO_REALTIME=1 skips it
/// (the test suite sets it so SCHED_FIFO processes cannot starve the observers).
bool try_enable_realtime(const char* process_name, int priority = 80);

}  // namespace rpc::runtime
