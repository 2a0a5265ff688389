// rpc_logger: the supervisor's --log recorder of multi-process launches. An LCM event log (the
// format of lcm-logger: lcm-logplayer, lcm::LogFile, ./rpc log2mcap read it) of every channel.
//
//   rpc_logger --lcm URL [--name N] FILE
//
// Why not lcm-logger itself: a lockstep run goes as fast as the host allows and a socket reader
// falls behind when the host is busy (a build, a browser); lcm-logger (liblcm 1.3.1: a receive
// thread, a ring of 4 MiB at most, then its queue) lost the last seconds of runs on a loaded
// 2-core machine (the CI's test_balance_e2e), and on SIGINT leaves what is still in its socket.
// Here: LcmBus reads every datagram in this thread from a 64 MiB socket buffer (as root
// SO_RCVBUFFORCE lifts net.core.rmem_max: ~4 s of a 3x-real-time humanoid run), the events go
// through rpc::bus::LogWriter (a prefaulted ring and a writer thread), and a stop (SIGINT /
// SIGTERM, which the supervisor sends after every other process has stopped) drains the socket
// until it has been quiet for 0.2 s. What LcmBus refuses (not LCM, bad fragments) is counted and
// reported, not logged. lcm-logger still works on any launch (`./rpc up ... ` + `lcm-logger`).
#include <cstdio>
#include <string>

#include "rpc/bus/lcm_bus.hpp"
#include "rpc/bus/log_writer.hpp"
#include "rpc/runtime/clock.hpp"
#include "rpc/runtime/shutdown.hpp"

int main(int argc, char** argv) {
  std::string url, file;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--lcm" && i + 1 < argc) {
      url = argv[++i];
    } else if (a == "--name" && i + 1 < argc) {
      ++i;
    } else if (!a.empty() && a[0] != '-' && file.empty()) {
      file = a;
    } else {
      std::fprintf(stderr, "usage: rpc_logger --lcm URL [--name N] FILE\n");
      return 2;
    }
  }
  if (file.empty()) {
    std::fprintf(stderr, "usage: rpc_logger --lcm URL [--name N] FILE\n");
    return 2;
  }
  rpc::runtime::install_shutdown_handlers();
  try {
    url = rpc::bus::resolve_lcm_url(url);
    if (url.rfind("udpm://", 0) == 0 && url.find("recv_buf_size") == std::string::npos)
      url += (url.find('?') == std::string::npos ? "?" : "&") + std::string("recv_buf_size=67108864");
    rpc::bus::LcmBusOptions opt;
    opt.kernel_filter = false;
    rpc::bus::LcmBus bus(url, opt);
    rpc::bus::LogWriter log(file);
    bus.subscribe_raw("", [&log](const rpc::bus::RawMessage& m) {
      log.append(m.channel, m.data, m.size, rpc::runtime::wall_us());
    });
    while (!rpc::runtime::shutdown_requested()) bus.handle(100000);
    // Stopped: what is still in the socket belongs to the run.
    while (bus.handle(200000) > 0) {
    }
    log.close();
    const auto st = log.stats();
    const int64_t refused = bus.stats().total_rejected();
    std::printf("[logger] %s: %lld events, %.1f MB (socket buffer %d kB%s%s)\n", file.c_str(),
                static_cast<long long>(st.events), static_cast<double>(st.bytes) * 1e-6, bus.receive_buffer_bytes() / 1024,
                refused > 0 ? ", refused datagrams: " : "", refused > 0 ? std::to_string(refused).c_str() : "");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rpc_logger: %s\n", e.what());
    return 1;
  }
}
