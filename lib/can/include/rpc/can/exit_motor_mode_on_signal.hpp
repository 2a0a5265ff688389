// Crash / signal safety for a MotorBus: while an ExitMotorModeOnSignal is alive,
//  - a fatal signal (SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT) sends exit-motor-mode to every motor
//    of the bus (MotorBus::sendExitMotorMode(), one send(2) per motor), then re-raises the signal
//    with its default action, so the process still dies with the original signal / core dump;
//  - SIGINT, SIGTERM and SIGHUP only set a flag (shutdownRequested()); the process shell then
//    stops its loop and calls MotorBus::stop() (or damps first), i.e. shutdown stays cooperative.
// The bus is published to the handler through a file-scope lock-free atomic pointer and flag: the
// single documented exception to "no globals" in this library (a signal handler has no other way
// to reach it). Only one instance may exist at a time. Async-signal-safe only with socket
// transports (CanSocket, UdpCanTransport); LoopbackCanBus takes a mutex.
// SIGKILL and power loss cannot be caught: the motor drivers' own CAN timeout covers those.
#pragma once

#include <csignal>

#include "rpc/can/motor_bus.hpp"

namespace rpc::can {

class ExitMotorModeOnSignal {
 public:
  /// Installs the handlers. Throws std::logic_error if another instance is alive.
  explicit ExitMotorModeOnSignal(const MotorBus& bus);
  /// Restores the previous handlers.
  ~ExitMotorModeOnSignal();
  ExitMotorModeOnSignal(const ExitMotorModeOnSignal&) = delete;
  ExitMotorModeOnSignal& operator=(const ExitMotorModeOnSignal&) = delete;

  /// True once SIGINT, SIGTERM or SIGHUP arrived while an instance was alive.
  static bool shutdownRequested() noexcept;
  /// Signal number of the last shutdown request (0 if none).
  static int shutdownSignal() noexcept;

 private:
  static constexpr int kSignals = 8;
  struct sigaction previous_[kSignals];
};

}  // namespace rpc::can
