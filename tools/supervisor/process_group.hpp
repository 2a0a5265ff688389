// The supervised processes of one launch: start in order (each in its own
// process group, LCM_DEFAULT_URL inherited), wait for readiness (its first
// PROCESS_STATUS), watch for exits, stop in reverse order (SIGTERM, then
// SIGKILL after the stop timeout).
#pragma once

#include <sys/types.h>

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
  /// exited (returns 1, naming it and its exit code or signal).
  int watch(double duration_s);
  /// Stops every still-running process in reverse start order; returns `code`.
  int stop_all(int code);

 private:
  struct Child {
    ProcessSpec spec;
    pid_t pid = -1;
    bool running = false;
  };
  /// Reaps exited children; returns the index of one that exited, or -1.
  int reap(int* status);
  bool stop_one(Child& c);

  rpc::bus::Bus& bus_;
  ProcessMonitor& monitor_;
  double stop_timeout_s_;
  std::vector<Child> children_;
};

/// "exited with code 3" / "was killed by signal 9 (Killed)".
std::string describe_exit(int status);

}  // namespace rpc::supervisor
