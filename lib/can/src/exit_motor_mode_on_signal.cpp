#include "rpc/can/exit_motor_mode_on_signal.hpp"

#include <atomic>
#include <stdexcept>

namespace rpc::can {
namespace {

// Documented exception to "no globals": the only way for a signal handler to reach the bus.
std::atomic<const MotorBus*> g_signal_bus{nullptr};
volatile std::sig_atomic_t g_shutdown_signal = 0;

constexpr int kHandled[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGINT, SIGTERM, SIGHUP};

bool isFatal(int sig) {
  return sig == SIGSEGV || sig == SIGBUS || sig == SIGFPE || sig == SIGILL || sig == SIGABRT;
}

extern "C" void onSignal(int sig) {
  if (!isFatal(sig)) {
    g_shutdown_signal = sig;
    return;
  }
  const MotorBus* bus = g_signal_bus.load();
  if (bus != nullptr) bus->sendExitMotorMode();
  // Default action, then re-raise: the process dies with the original signal.
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  sigaction(sig, &dfl, nullptr);
  raise(sig);
}

}  // namespace

ExitMotorModeOnSignal::ExitMotorModeOnSignal(const MotorBus& bus) {
  static_assert(sizeof(kHandled) / sizeof(kHandled[0]) == kSignals, "signal table size");
  const MotorBus* expected = nullptr;
  if (!g_signal_bus.compare_exchange_strong(expected, &bus)) {
    throw std::logic_error("ExitMotorModeOnSignal: another instance is alive");
  }
  g_shutdown_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  for (int i = 0; i < kSignals; ++i) sigaction(kHandled[i], &sa, &previous_[i]);
}

ExitMotorModeOnSignal::~ExitMotorModeOnSignal() {
  for (int i = 0; i < kSignals; ++i) sigaction(kHandled[i], &previous_[i], nullptr);
  g_signal_bus.store(nullptr);
}

bool ExitMotorModeOnSignal::shutdownRequested() noexcept { return g_shutdown_signal != 0; }

int ExitMotorModeOnSignal::shutdownSignal() noexcept { return g_shutdown_signal; }

}  // namespace rpc::can
