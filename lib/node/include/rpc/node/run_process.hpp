// run_process: the whole `main` of a process: one node over real LCM.
//
//   int main(int argc, char** argv) {
//     return rpc::node::run_process(argc, argv, {"controller", kUsage, &make_controller});
//   }
//
// It parses the common arguments (rpc::runtime::ProcessArgs: --config, --lcm, --name, extras),
// prints the usage for --help (exit 0) or a missing --config when the node needs one (exit 2),
// installs the SIGINT/SIGTERM/SIGHUP handlers, applies the real-time placement given by
// --rt-priority N (SCHED_FIFO + mlockall), --cpus LIST (CPU affinity, e.g. "1" or "0,1") and
// --rt-wait sleep|spin (how the host waits between ticks; spin only with --cpus:
// rpc/runtime/spin_wait.hpp) — the supervisor passes them from the launch file;
// RPC_NO_REALTIME=1 skips them (and sleeps) —, opens the
// LcmBus, builds the node (an exception there: its message, exit 1), runs the host loop and
// returns the node's exit code (0 after a stop request).
#pragma once

#include <functional>
#include <memory>

#include "rpc/node/node.hpp"
#include "rpc/runtime/spin_wait.hpp"

namespace rpc::node {

struct NodeFactory {
  const char* kind;   ///< default process name, e.g. "controller"
  const char* usage;  ///< one line: "controller --config FILE [--wbc ihwbc|wbic]"
  std::function<std::unique_ptr<Node>(NodeContext&)> make;
  bool needs_config = true;
};

int run_process(int argc, char** argv, const NodeFactory& factory);

/// Runs `node` on `bus` until it finishes or a stop is requested (the loop of run_process,
/// reusable by tools that own their bus). Returns the exit code. Between wake-ups it sleeps in
/// poll, or with WaitMode::kSpin busy-waits, looking at the bus (and the node's descriptors)
/// every rpc::runtime::kSpinCheckNs.
int run_node(Node& node, rpc::bus::Bus& bus, rpc::runtime::WaitMode mode = rpc::runtime::WaitMode::kSleep);

/// Applies --rt-priority / --cpus from `args` (no-op without them or with RPC_NO_REALTIME=1);
/// logs one line saying what was obtained. Returns how to wait between ticks: kSpin when
/// --rt-wait spin was given and the CPU affinity was applied, else kSleep. Throws
/// std::invalid_argument for a bad --rt-wait or --rt-wait spin without --cpus.
rpc::runtime::WaitMode apply_realtime(const rpc::runtime::ProcessArgs& args, const rpc::runtime::Logger& log);

}  // namespace rpc::node
