// rpc_heartbeat --name NAME [--exit-after S] [--exit-code C]
// Publishes PROCESS_STATUS at 10 Hz until SIGINT/SIGTERM (or --exit-after).
#include <cstdlib>

#include "rpc/runtime/lcm_node.hpp"
#include "rpc/runtime/log.hpp"
#include "rpc/runtime/loop_stats.hpp"
#include "rpc/runtime/process_args.hpp"
#include "rpc/runtime/rate_loop.hpp"
#include "rpc/runtime/shutdown.hpp"
#include "rpc/runtime/status_publisher.hpp"

int main(int argc, char** argv) {
  using namespace rpc::runtime;
  try {
    const ProcessArgs args = parse_process_args(argc, argv, "heartbeat");
    set_log_name(args.name.c_str());
    install_shutdown_handlers();
    LcmNode node(args.lcm_url);
    LoopStats stats(100);
    StatusPublisher status(node, stats, args.name);
    RateLoop loop(0.01);
    const double exit_after = std::atof(args.get("exit-after", "0").c_str());
    const int exit_code = std::atoi(args.get("exit-code", "0").c_str());
    stats.set_state(rpc::process_status_t::STATE_RUNNING);
    loop.start();
    while (!shutdown_requested()) {
      stats.tick_begin();
      stats.tick_end();
      status.maybe_publish();
      if (exit_after > 0 && static_cast<double>(loop.ticks()) * loop.period_s() >= exit_after) return exit_code;
      loop.wait();
    }
    return 0;
  } catch (const std::exception& e) {
    log_error("%s", e.what());
    return 1;
  }
}
