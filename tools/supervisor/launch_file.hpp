// Launch file: the ordered list of processes the supervisor starts.
//
//   config/launch/<name>.yaml
//   description: humanoid in MuJoCo, balancing      # optional
//   lcm_url: udpm://239.255.76.67:7667?ttl=0         # optional
//   auth: {key: ~/.config/rpc/auth.key}              # or `auth: none`. With a key, every process
//                                   # gets --auth-key KEY (and RPC_AUTH_KEY in its environment):
//                                   # commands that move the robot are signed and verified
//                                   # (lib/auth). Default: on, with $RPC_AUTH_KEY or
//                                   # ~/.config/rpc/auth.key, for launches whose name has "_hw";
//                                   # none for the others (simulation)
//   processes:
//     - name: sim_bridge            # also the PROCESS_STATUS name it publishes
//       exec: sim_bridge            # binary in <build>/bin, or a path relative to the repo
//       args: [--config, config/sim/humanoid_mujoco.yaml]
//       wait_ready: true            # wait for its first PROCESS_STATUS (default true)
//       ready_timeout: 10           # [s]
//       role: service               # service (default): must not exit;
//                                   # scenario: its exit ends the run (0 = success)
//       realtime: {priority: 80, cpus: "1"}   # optional: SCHED_FIFO priority (mlockall) and CPU
//                                   # affinity of the process (--rt-priority / --cpus); the
//                                   # servo path (bridge, estimator, controller) uses it.
//                                   # wait: spin (default sleep) busy-waits between ticks instead
//                                   # of sleeping (rpc/runtime/spin_wait.hpp): the CPU never
//                                   # idles, at the price of that whole CPU. Only with cpus;
//                                   # refused when another process pinned there does not have a
//                                   # higher priority (it would starve). The supervisor and the
//                                   # processes without cpus then keep off the spinning CPUs
//       restart: {policy: on-failure, max: 3, backoff: 0.2}
//                                   # never (default): its exit stops the launch (exit 1);
//                                   # on-failure: a non-zero exit or a signal restarts it after
//                                   # backoff * 2^(n-1) s, at most `max` times (then: stop);
//                                   # always: any exit restarts it
//       liveness: {timeout: 0.15, on_hang: restart}
//                                   # a running process that sends no PROCESS_STATUS (20 Hz) for
//                                   # `timeout` s (default 1.0) is hung: report (default: named
//                                   # once, and again when it recovers), restart (SIGKILL, then the
//                                   # restart policy; `never` stops the launch) or stop (the launch)
#pragma once

#include <set>
#include <string>
#include <vector>

#include "rpc/runtime/spin_wait.hpp"

namespace rpc::supervisor {

struct ProcessSpec {
  std::string name;
  std::string exec;        // as written
  std::string resolved;    // absolute path of the binary
  std::vector<std::string> args;
  bool wait_ready = true;
  double ready_timeout_s = 10.0;
  bool scenario = false;
  int rt_priority = 0;  ///< 0: none
  std::string cpus;     ///< "": no affinity
  rpc::runtime::WaitMode rt_wait = rpc::runtime::WaitMode::kSleep;  ///< kSpin: only with cpus
  enum class Restart { kNever, kOnFailure, kAlways };
  Restart restart = Restart::kNever;
  int max_restarts = 3;
  double restart_backoff_s = 0.2;
  enum class OnHang { kReport, kRestart, kStop };
  double liveness_timeout_s = 1.0;
  OnHang on_hang = OnHang::kReport;
};

struct LaunchFile {
  std::string name;
  std::string path;
  std::string description;
  std::string lcm_url;
  std::string auth_key;  ///< "": no authentication
  std::vector<ProcessSpec> processes;
};

/// "1" or "0,1" -> {0, 1} (the `cpus` of a launch file); empty for anything else.
std::set<int> parse_cpu_list(const std::string& list);

/// A launch that spins (`realtime: {wait: spin}`) owns those CPUs: this process (the supervisor)
/// moves off them, and with it what it starts without cpus of its own (RPC_NO_REALTIME=1: no-op).
void keep_off_spinning_cpus(const LaunchFile& launch);

/// Names of the launch files (without .yaml) in `dir`, sorted.
std::vector<std::string> list_launches(const std::string& dir);

/// Loads `<dir>/<name>.yaml`. Throws rpc::config::ConfigError for a bad file
/// and std::runtime_error for an unknown name (listing the available ones).
LaunchFile load_launch(const std::string& dir, const std::string& name);

/// Resolves every `exec` against `bin_dir` and `repo_root`; throws
/// std::runtime_error naming the first process whose binary is missing.
void resolve_binaries(LaunchFile& launch, const std::string& bin_dir, const std::string& repo_root);

}  // namespace rpc::supervisor
