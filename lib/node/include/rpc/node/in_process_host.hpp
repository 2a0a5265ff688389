// InProcessHost: the nodes of a launch in one process, over one MemoryBus, in one thread.
// Deliveries follow publication order (MemoryBus), so a lockstep run is the same sequence of
// SENSORS / JOINT_COMMAND every time, and the same as the multi-process run when every event
// names the robot time at which it takes effect.
// With a mirror URL every publication also goes out on that LCM URL (lcm-logger, lcm-spy and
// the console see everything), and messages from outside (the console's OPERATOR, ESTOP ...)
// are injected into the memory bus; the host's own datagrams are not heard back. The mirror's
// sends happen on a thread of their own (rpc::bus::AsyncPublisher): the servo thread makes no
// system call for them.
// run(): start() every node in order, then loop { deliver all; poll every node } until a node
// finishes (its exit code), the wall duration passes, or a stop is requested; stop() in reverse.
// Between wake-ups it sleeps (in the mirror's poll, or clock_nanosleep) or, with
// set_wait_mode(kSpin) on a pinned thread, busy-waits (rpc/runtime/spin_wait.hpp), looking at the
// mirror every rpc::runtime::kSpinCheckNs.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rpc/bus/async_publisher.hpp"
#include "rpc/bus/lcm_bus.hpp"
#include "rpc/bus/memory_bus.hpp"
#include "rpc/node/node.hpp"
#include "rpc/runtime/spin_wait.hpp"

namespace rpc::node {

class InProcessHost {
 public:
  /// `mirror_url` empty: no LCM at all.
  explicit InProcessHost(const std::string& mirror_url = "");
  ~InProcessHost();

  rpc::bus::MemoryBus& bus() { return *bus_; }
  /// The mirror's sender (nullptr without a mirror): sent / dropped counts.
  const rpc::bus::AsyncPublisher* mirror_sender() const { return mirror_sender_.get(); }
  /// A context for a node of this host.
  NodeContext context(const rpc::runtime::ProcessArgs& args) { return NodeContext{*bus_, args, true}; }
  void add(std::unique_ptr<Node> node);
  /// How run() waits between wake-ups (default: sleep). Spin only on a thread pinned to its CPU.
  void set_wait_mode(rpc::runtime::WaitMode mode) { wait_mode_ = mode; }
  const std::vector<std::unique_ptr<Node>>& nodes() const { return nodes_; }
  /// 0 duration: until a node finishes or a stop request. Returns the finishing node's code
  /// (0 after a stop request or the duration; 1 when a node threw).
  int run(double duration_s = 0.0);

 private:
  std::unique_ptr<rpc::bus::LcmBus> mirror_;
  std::unique_ptr<rpc::bus::AsyncPublisher> mirror_sender_;  ///< sends on mirror_, off the servo thread
  std::unique_ptr<rpc::bus::MemoryBus> bus_;
  std::vector<std::unique_ptr<Node>> nodes_;
  rpc::runtime::WaitMode wait_mode_ = rpc::runtime::WaitMode::kSleep;
};

}  // namespace rpc::node
