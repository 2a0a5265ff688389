// ProcessMonitor: the supervisor's view of its processes, from their PROCESS_STATUS heartbeats
// (the supervisor-side status node). Knows, per process name, when it last spoke (CLOCK_MONOTONIC),
// its state, pid, tick and last error; readiness = its first PROCESS_STATUS.
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "rpc/bus/bus.hpp"
#include "rpc/process_status_t.hpp"

namespace rpc::supervisor {

struct ProcessView {
  int64_t last_heard_us = -1;  ///< CLOCK_MONOTONIC of the newest PROCESS_STATUS
  int64_t count = 0;
  rpc::process_status_t last{};
};

class ProcessMonitor {
 public:
  /// Subscribes to PROCESS_STATUS on `bus`.
  explicit ProcessMonitor(rpc::bus::Bus& bus);
  bool ready(const std::string& name) const;
  const ProcessView* find(const std::string& name) const;
  /// Feeds one status (what the subscription does; tests call it directly).
  void on_status(const rpc::process_status_t& m, int64_t now_mono_us);

 private:
  std::map<std::string, ProcessView> views_;
};

}  // namespace rpc::supervisor
