// ProcessMonitor: the supervisor's view of its processes, from their PROCESS_STATUS heartbeats
// (the supervisor-side status node). Knows, per process name, when it last spoke (CLOCK_MONOTONIC),
// its state, pid, tick and last error; readiness = its first PROCESS_STATUS. It also keeps each
// process's run record (robot time against wall time between its first and last running status,
// the windowed compute percentiles) for the run summary the supervisor prints at the end.
#pragma once

#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "rpc/bus/bus.hpp"
#include "rpc/process_status_t.hpp"

namespace rpc::supervisor {

/// One process over a run, from its statuses in state RUNNING with ticks.
struct RunRecord {
  int64_t ticks0 = -1, utime0 = 0, wall0 = 0, misses0 = 0;  ///< first running status
  int64_t ticks1 = 0, utime1 = 0, wall1 = 0, misses1 = 0;   ///< newest running status
  std::vector<double> p50_us, p99_us;          ///< one per status (its window)
  double max_us = 0.0;

  double robot_s() const { return static_cast<double>(utime1 - utime0) * 1e-6; }
  double wall_s() const { return static_cast<double>(wall1 - wall0) * 1e-6; }
  /// Robot time over wall time between the first and newest running status (0: too short).
  double real_time_factor() const;
  /// Ticks per wall second over the same span.
  double tick_rate_hz() const;
  int64_t deadline_misses() const { return misses1 - misses0; }
  double median_p50_us() const;
  double median_p99_us() const;
};

struct ProcessView {
  int64_t last_heard_us = -1;  ///< CLOCK_MONOTONIC of the newest PROCESS_STATUS
  int64_t count = 0;
  int expected_pid = 0;        ///< the pid the supervisor started under this name (0: any)
  uint64_t source = 0;         ///< the publisher its statuses come from (bound on the first one)
  bool bound = false;
  rpc::process_status_t last{};
  RunRecord run;
};

class ProcessMonitor {
 public:
  /// Subscribes to PROCESS_STATUS on `bus`.
  explicit ProcessMonitor(rpc::bus::Bus& bus);
  bool ready(const std::string& name) const;
  /// True once the process `name` with this pid sent a PROCESS_STATUS (a restarted process is a
  /// new pid under the same name).
  bool heard_from(const std::string& name, int pid) const;
  const ProcessView* find(const std::string& name) const;
  /// The supervisor started `name` as `pid`: from now on only that pid's statuses, from the
  /// socket its first one came from, count for `name` (a stray or replayed PROCESS_STATUS cannot
  /// fake a process alive, nor make it look hung). Without any expect(), every status counts (in
  /// process, where all nodes share one pid and one bus).
  void expect(const std::string& name, int pid);
  /// Feeds one status (what the subscription does; tests call it directly). False when refused.
  bool on_status(const rpc::process_status_t& m, int64_t now_mono_us, uint64_t source = 0);
  /// Statuses refused as stray (unknown name or pid, another source).
  int64_t stray() const { return stray_; }
  const std::map<std::string, ProcessView>& views() const { return views_; }
  /// The run summary: per process ticks, robot and wall seconds, real-time factor, median of the
  /// windowed compute p50 / p99. As a table for people, or as YAML (`--summary FILE`).
  void print_summary(std::FILE* out) const;
  void write_summary_yaml(std::FILE* out, const std::string& launch, const std::string& mode) const;

 private:
  std::map<std::string, ProcessView> views_;
  bool expecting_ = false;
  int64_t stray_ = 0;
};

}  // namespace rpc::supervisor
