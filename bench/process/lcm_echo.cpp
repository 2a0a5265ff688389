// lcm_echo: the reference hop of the latency benchmark. Subscribes to one channel and republishes
// every message's bytes unchanged on another (no decode, no validation, no work), on the same
// transport the nodes use (rpc::bus::LcmBus: LCM's UDP multicast wire protocol, the kernel
// channel filter), so one logger's receive stamps give the cost of a bare LCM hop (wake-up,
// receive, send) in the same run as the servo path it is compared with.
//   lcm_echo --lcm URL [--from SENSORS] [--to SENSORS_ECHO] [--rt-priority N] [--cpus LIST]
#include <poll.h>

#include <cstdio>
#include <string>

#include "rpc/bus/lcm_bus.hpp"
#include "rpc/node/run_process.hpp"
#include "rpc/runtime/log.hpp"
#include "rpc/runtime/process_args.hpp"
#include "rpc/runtime/shutdown.hpp"

int main(int argc, char** argv) {
  rpc::runtime::Logger log("lcm_echo");
  try {
    const auto args = rpc::runtime::parse_process_args(argc, argv, "lcm_echo");
    rpc::runtime::install_shutdown_handlers();
    rpc::bus::LcmBus bus(args.lcm_url);
    const std::string from = args.get("from", "SENSORS"), to = args.get("to", "SENSORS_ECHO");
    long count = 0;
    bus.subscribe_raw(from, [&](const rpc::bus::RawMessage& m) {
      bus.publish_raw(to, m.data, m.size);
      ++count;
    });
    rpc::node::apply_realtime(args, log);
    pollfd fd{bus.fileno(), POLLIN, 0};
    while (!rpc::runtime::shutdown_requested()) {
      if (::poll(&fd, 1, 100) > 0) bus.handle(0);
    }
    log.info("echoed %ld messages %s -> %s", count, from.c_str(), to.c_str());
    return 0;
  } catch (const std::exception& e) {
    log.error("%s", e.what());
    return 1;
  }
}
