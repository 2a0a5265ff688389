// The supervised processes of one launch: start in order (each in its own process group,
// LCM_DEFAULT_URL inherited, PR_SET_PDEATHSIG = SIGTERM so that no child outlives the supervisor,
// however it dies), wait for readiness (its first PROCESS_STATUS), watch them like a watchdog,
// stop in reverse order (SIGTERM, then SIGKILL after the stop timeout).
//
// Watching (watch()), per process, with its launch-file policy (launch_file.hpp):
//   - exit: a scenario's exit ends the run; a service's exit is restarted when its restart
//     policy allows (after backoff * 2^(n-1) s, at most max times), else the launch stops (1);
//   - hang: no PROCESS_STATUS for liveness.timeout s while it runs (a SIGSTOPped or spinning
//     process): named at once with how long it has been silent; then report (nothing more, and a
//     line when it speaks again), restart (SIGKILL: handled as a failed exit, so the restart
//     policy decides) or stop (the launch, exit 1). A restarted process gets ready_timeout for
//     its first PROCESS_STATUS before liveness applies again.
// Every decision is one line on stdout / stderr naming the process, its pid and the reason.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "launch_file.hpp"
#include "process_monitor.hpp"
#include "rpc/bus/bus.hpp"

namespace rpc::supervisor {

class ProcessGroup {
 public:
  ProcessGroup(rpc::bus::Bus& bus, ProcessMonitor& monitor, double stop_timeout_s);

  /// Starts `spec`, prints its pid, waits for readiness when asked. Returns
  /// false (after printing why) if it could not start or died while starting.
  bool start(const ProcessSpec& spec);
  /// Watches until Ctrl-C (returns 0), `duration_s` elapsed (> 0, returns 0),
  /// a scenario process exited (0 if it succeeded, else 1) or a service process
  /// exited or hung beyond what its policy allows (returns 1, naming it).
  int watch(double duration_s);
  /// Stops every still-running process in reverse start order; returns `code`.
  int stop_all(int code);
  /// Restarts so far of the process `name` (0 if none or unknown).
  int restarts(const std::string& name) const;

 private:
  struct Child {
    ProcessSpec spec;
    pid_t pid = -1;
    bool running = false;
    int restarts = 0;
    int64_t started_us = 0;           ///< CLOCK_MONOTONIC of the (re)start
    int64_t restart_at_us = -1;       ///< a restart is pending for then
    bool hung = false;                ///< reported hung, not heard since
    bool killed_as_hung = false;      ///< SIGKILLed by the liveness policy
  };
  /// fork + exec of `c.spec` with the child set-up; false (after printing why) on failure.
  bool spawn(Child& c);
  /// Reaps exited children; returns the index of one that exited, or -1.
  int reap(int* status);
  bool stop_one(Child& c);
  /// The exit of a service child: schedules its restart (true) or says the launch must stop.
  bool handle_exit(Child& c, int status);
  /// Liveness of every running child; returns false when a policy stops the launch.
  bool check_liveness(int64_t now);
  void run_pending_restarts(int64_t now);

  rpc::bus::Bus& bus_;
  ProcessMonitor& monitor_;
  double stop_timeout_s_;
  std::vector<Child> children_;
};

/// "exited with code 3" / "was killed by signal 9 (Killed)".
std::string describe_exit(int status);

}  // namespace rpc::supervisor
