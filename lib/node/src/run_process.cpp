#include "rpc/node/run_process.hpp"

#include <poll.h>
#include <sched.h>
#include <sys/mman.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "rpc/bus/lcm_bus.hpp"
#include "rpc/runtime/clock.hpp"
#include "rpc/runtime/shutdown.hpp"

namespace rpc::node {

rpc::runtime::WaitMode apply_realtime(const rpc::runtime::ProcessArgs& args, const rpc::runtime::Logger& log) {
  using rpc::runtime::WaitMode;
  const bool want_prio = args.has("rt-priority"), want_cpus = args.has("cpus");
  WaitMode wait = WaitMode::kSleep;
  if (args.has("rt-wait") && !rpc::runtime::parse_wait_mode(args.get("rt-wait"), &wait)) {
    throw std::invalid_argument("--rt-wait: expected sleep or spin, got '" + args.get("rt-wait") + "'");
  }
  if (wait == WaitMode::kSpin && !want_cpus) {
    throw std::invalid_argument("--rt-wait spin needs --cpus: spinning costs a whole CPU, only a pinned one");
  }
  if (!want_prio && !want_cpus) return WaitMode::kSleep;
  const char* off = std::getenv("RPC_NO_REALTIME");
  if (off != nullptr && std::strcmp(off, "1") == 0) {
    log.info("real time: skipped (RPC_NO_REALTIME=1)%s", wait == WaitMode::kSpin ? "; sleeps between ticks, no spin" : "");
    return WaitMode::kSleep;
  }
  std::string got;
  bool pinned = false;
  if (want_cpus) {
    cpu_set_t set;
    CPU_ZERO(&set);
    const std::string list = args.get("cpus");
    std::size_t i = 0;
    while (i < list.size()) {
      const std::size_t comma = std::min(list.find(',', i), list.size());
      CPU_SET(std::atoi(list.substr(i, comma - i).c_str()), &set);
      i = comma + 1;
    }
    pinned = sched_setaffinity(0, sizeof(set), &set) == 0;
    got += pinned ? "cpus " + list : "cpus " + list + " refused (" + std::strerror(errno) + ")";
  }
  if (want_prio) {
    sched_param p{};
    p.sched_priority = std::atoi(args.get("rt-priority").c_str());
    const bool fifo = sched_setscheduler(0, SCHED_FIFO, &p) == 0;
    const bool locked = mlockall(MCL_CURRENT | MCL_FUTURE) == 0;
    got += std::string(got.empty() ? "" : ", ") + (fifo ? "SCHED_FIFO " + args.get("rt-priority") : "SCHED_FIFO refused") +
           (locked ? ", memory locked" : ", mlockall refused");
  }
  if (wait == WaitMode::kSpin) {
    if (!pinned) wait = WaitMode::kSleep;
    got += pinned ? ", spins between ticks (that CPU is all its own)" : ", no spin (not pinned): sleeps between ticks";
  }
  log.info("real time: %s", got.c_str());
  return wait;
}

namespace {
// Waits up to `wait_us` for the bus or `fds`, sleeping in poll or spinning
// (rpc::runtime::spin_wait_until_ns), looking every kSpinCheckNs (zero-timeout ppoll or
// bus.handle(0)). Returns false when the bus failed.
bool wait_for_input(rpc::bus::Bus& bus, std::vector<pollfd>& fds, int64_t wait_us, rpc::runtime::WaitMode mode) {
  if (mode != rpc::runtime::WaitMode::kSpin) {
    if (fds.empty()) return bus.handle(wait_us) >= 0;
    timespec ts{static_cast<time_t>(wait_us / 1000000), static_cast<long>((wait_us % 1000000) * 1000)};
    ::ppoll(fds.data(), fds.size(), &ts, nullptr);
    return bus.handle(0) >= 0;
  }
  timespec zero{0, 0};
  const int r = rpc::runtime::spin_wait_until_ns(rpc::runtime::mono_ns() + wait_us * 1000, [&] {
    return fds.empty() ? bus.handle(0) : ::ppoll(fds.data(), fds.size(), &zero, nullptr);
  });
  if (fds.empty() && r < 0) return false;
  return bus.handle(0) >= 0;  // (what came since the last look, then the tick)
}
}  // namespace

int run_node(Node& node, rpc::bus::Bus& bus, rpc::runtime::WaitMode mode) {
  node.start();
  // Descriptors to wait on: the bus and the node's own (when it has any).
  std::vector<pollfd> fds;
  for (int fd : node.wait_fds()) fds.push_back(pollfd{fd, POLLIN, 0});
  if (!fds.empty() && bus.fileno() >= 0) fds.push_back(pollfd{bus.fileno(), POLLIN, 0});
  while (!rpc::runtime::shutdown_requested() && !node.exit_code()) {
    const int64_t now = rpc::runtime::mono_us();
    const int64_t wait = std::clamp<int64_t>(node.wakeup_us() - now, 0, 20000);
    if (!wait_for_input(bus, fds, wait, mode)) {
      node.log().error("the bus failed");
      break;
    }
    node.poll(rpc::runtime::mono_us());
  }
  node.stop();
  return node.exit_code().value_or(0);
}

int run_process(int argc, char** argv, const NodeFactory& f) {
  rpc::runtime::Logger log(f.kind);
  try {
    const rpc::runtime::ProcessArgs args = rpc::runtime::parse_process_args(argc, argv, f.kind);
    log.set_name(args.name.c_str());
    rpc::runtime::set_log_name(args.name.c_str());
    if (args.help) {
      std::fprintf(stderr, "usage: %s\n", f.usage);
      return 0;
    }
    if (f.needs_config && args.config.empty()) {
      std::fprintf(stderr, "usage: %s\n", f.usage);
      return 2;
    }
    rpc::runtime::install_shutdown_handlers();
    rpc::bus::LcmBus bus(args.lcm_url);
    NodeContext ctx{bus, args, false};
    std::unique_ptr<Node> node = f.make(ctx);
    const rpc::runtime::WaitMode wait = apply_realtime(args, log);
    return run_node(*node, bus, wait);
  } catch (const std::exception& e) {
    log.error("%s", e.what());
    return 1;
  }
}

}  // namespace rpc::node
