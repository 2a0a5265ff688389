// Node: one process's logic as a class a test can drive: it subscribes to its inputs on a Bus in
// its constructor, reacts in the handlers, does its timed work in poll(), and publishes through
// the same Bus. A host runs it:
//   - run_process() (run_process.hpp): one node per process over an LcmBus (every `main`);
//   - InProcessHost (in_process_host.hpp): all the nodes of a launch over one MemoryBus;
//   - a unit test: a MemoryBus, the node, and bus.handle() / poll() calls it controls.
// The host's loop: bus.handle(until wakeup_us()) -> poll(now) -> ... until exit_code() or a
// stop request; then stop().
// Every node publishes PROCESS_STATUS through its StatusReporter (20 Hz of wall time, from
// poll(), and at once on demand), with the bus's rejection counters folded in.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "rpc/bus/bus.hpp"
#include "rpc/node/status_reporter.hpp"
#include "rpc/runtime/log.hpp"
#include "rpc/runtime/process_args.hpp"

namespace rpc::node {

constexpr int64_t kNever = std::numeric_limits<int64_t>::max();

/// What a host hands a node.
struct NodeContext {
  rpc::bus::Bus& bus;
  rpc::runtime::ProcessArgs args;  ///< its command line (--config, --name, extras)
  bool in_process = false;         ///< sharing a process (and a MemoryBus) with other nodes
};

class Node {
 public:
  /// `kind` is the default name ("controller"); args.name overrides it.
  Node(NodeContext& ctx, const char* kind, int stats_window = 2000);
  virtual ~Node() = default;
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  /// Once, before the first poll().
  virtual void start() {}
  /// Timed work, after every handle() round and at wakeup_us(). The base publishes the status.
  virtual void poll(int64_t now_mono_us);
  /// CLOCK_MONOTONIC [us] at which poll() must run next (the status period at the latest).
  virtual int64_t wakeup_us() const { return status_.next_due_us(); }
  /// Last words: the final PROCESS_STATUS (state stopping).
  virtual void stop();
  /// Descriptors besides the bus the host must wake up for (the motor emulator's CAN sockets).
  virtual std::vector<int> wait_fds() const { return {}; }

  /// Set once the node has finished its job (a scenario): the run ends with this exit code.
  std::optional<int> exit_code() const { return exit_code_; }
  const std::string& name() const { return name_; }
  const rpc::runtime::Logger& log() const { return log_; }
  StatusReporter& status() { return status_; }
  rpc::bus::Bus& bus() { return bus_; }
  bool in_process() const { return in_process_; }

 protected:
  void finish(int code) { exit_code_ = code; }
  /// A message that decoded fine but whose content the node refuses (NaN, sizes, stale ...):
  /// counted as `invalid` on its channel, kept as the last error, status published soon.
  void reject_input(rpc::bus::ChannelStats& channel, const char* why);

 private:
  rpc::bus::Bus& bus_;
  std::string name_;
  bool in_process_;
  rpc::runtime::Logger log_;
  StatusReporter status_;
  std::optional<int> exit_code_;
};

}  // namespace rpc::node
