#include "rpc/runtime/shutdown.hpp"

#include <atomic>
#include <csignal>

namespace rpc::runtime {
namespace {
std::atomic<int> g_signal{0};
std::atomic<bool> g_stop{false};

extern "C" void on_signal(int sig) {
  g_signal.store(sig);
  g_stop.store(true);
}
}  // namespace

void install_shutdown_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: blocking calls return EINTR and loops re-check the flag
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGHUP, &sa, nullptr);  // a closed terminal stops the process (and the supervisor its children)
  std::signal(SIGPIPE, SIG_IGN);
}

bool shutdown_requested() { return g_stop.load(); }
int shutdown_signal() { return g_signal.load(); }
void request_shutdown() { g_stop.store(true); }

}  // namespace rpc::runtime
