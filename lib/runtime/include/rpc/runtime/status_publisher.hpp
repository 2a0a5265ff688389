// Publishes PROCESS_STATUS for one process at a fixed wall rate (10 Hz).
//
// The process shell calls `maybe_publish()` from its loop (outside the
// algorithm tick); it publishes when 1/rate has elapsed on CLOCK_MONOTONIC, and
// `publish_now()` on state changes and before exit.
#pragma once

#include <string>

#include "rpc/process_status_t.hpp"
#include "rpc/runtime/lcm_node.hpp"
#include "rpc/runtime/loop_stats.hpp"

namespace rpc::runtime {

class StatusPublisher {
 public:
  StatusPublisher(LcmNode& node, LoopStats& stats, std::string name, double rate_hz = 10.0,
                  std::string channel = "PROCESS_STATUS");
  /// Publishes when the period has elapsed. Returns true when it published.
  bool maybe_publish();
  void publish_now();
  const process_status_t& last() const { return msg_; }

 private:
  LcmNode& node_;
  LoopStats& stats_;
  std::string channel_;
  int64_t period_us_;
  int64_t next_us_ = 0;
  process_status_t msg_;
};

}  // namespace rpc::runtime
