// StatusReporter: a node's PROCESS_STATUS. Holds the LoopStats the node records its ticks and
// counters in, and publishes at 20 Hz of wall time (CLOCK_MONOTONIC; status is for people and
// the supervisor, never for control) and at once when asked (a state change, a rejection burst).
// The bus's rejection counters (per channel and reason) are added to messages_rejected and
// listed in the message's rejection breakdown.
// Real-time: record through stats() in the tick (no allocation); publish() runs outside it.
#pragma once

#include <cstdint>
#include <string>

#include "rpc/bus/bus.hpp"
#include "rpc/process_status_t.hpp"
#include "rpc/runtime/loop_stats.hpp"

namespace rpc::node {

class StatusReporter {
 public:
  StatusReporter(rpc::bus::Bus& bus, std::string name, int window, double rate_hz = 20.0);

  rpc::runtime::LoopStats& stats() { return stats_; }
  /// Publishes when the period has elapsed (or urgent() was called at least 50 ms ago).
  bool maybe_publish(int64_t now_mono_us);
  void publish();
  /// Ask for a publication within 50 ms (rate-limited), e.g. after a rejection or a fault.
  void urgent() { urgent_ = true; }
  void set_state(rpc::runtime::ProcessState s);
  int64_t next_due_us() const { return urgent_ ? std::min(next_us_, last_us_ + 50000) : next_us_; }
  const rpc::process_status_t& last() const { return msg_; }

 private:
  rpc::bus::Bus& bus_;
  rpc::runtime::LoopStats stats_;
  rpc::runtime::ProcessStats snapshot_;
  rpc::process_status_t msg_{};
  int64_t period_us_;
  int64_t next_us_ = 0;
  int64_t last_us_ = 0;
  bool urgent_ = false;
};

}  // namespace rpc::node
