// lcm_echo: the reference hop of the latency benchmark. Subscribes to one channel with liblcm
// (raw bytes, no decode) and republishes every message unchanged on another, so that one
// logger's receive stamps give the cost of a bare LCM hop (wake-up, receive, send) in the same
// run as the servo path it is compared with.
//   lcm_echo --lcm URL [--from SENSORS] [--to SENSORS_ECHO] [--rt-priority N] [--cpus LIST]
#include <lcm/lcm.h>
#include <poll.h>

#include <cstdio>
#include <string>

#include "rpc/node/run_process.hpp"
#include "rpc/runtime/log.hpp"
#include "rpc/runtime/process_args.hpp"
#include "rpc/runtime/shutdown.hpp"

namespace {
struct Echo {
  lcm_t* lcm;
  std::string to;
  long count = 0;
};
void on_message(const lcm_recv_buf_t* rbuf, const char*, void* user) {
  auto* e = static_cast<Echo*>(user);
  lcm_publish(e->lcm, e->to.c_str(), rbuf->data, rbuf->data_size);
  ++e->count;
}
}  // namespace

int main(int argc, char** argv) {
  rpc::runtime::Logger log("lcm_echo");
  const auto args = rpc::runtime::parse_process_args(argc, argv, "lcm_echo");
  rpc::runtime::install_shutdown_handlers();
  lcm_t* lcm = lcm_create(args.lcm_url.empty() ? nullptr : args.lcm_url.c_str());
  if (lcm == nullptr) {
    log.error("cannot start LCM on '%s'", args.lcm_url.c_str());
    return 1;
  }
  Echo e{lcm, args.get("to", "SENSORS_ECHO")};
  const std::string from = args.get("from", "SENSORS");
  lcm_subscribe(lcm, from.c_str(), &on_message, &e);
  rpc::node::apply_realtime(args, log);
  pollfd fd{lcm_get_fileno(lcm), POLLIN, 0};
  while (!rpc::runtime::shutdown_requested()) {
    if (::poll(&fd, 1, 100) > 0) lcm_handle(lcm);
  }
  log.info("echoed %ld messages %s -> %s", e.count, from.c_str(), e.to.c_str());
  lcm_destroy(lcm);
  return 0;
}
