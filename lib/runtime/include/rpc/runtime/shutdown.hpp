// Clean shutdown on SIGINT / SIGTERM / SIGHUP.
//
// `install_shutdown_handlers()` installs async-signal-safe handlers that only
// set a flag; the process loop polls `shutdown_requested()` and leaves its loop,
// running destructors (e.g. a hardware bridge sends exit-motor-mode frames).
// The flag is process-wide by nature (a signal is delivered to the process):
// it is the one documented global of the runtime.
#pragma once

namespace rpc::runtime {

void install_shutdown_handlers();
bool shutdown_requested();
/// Signal number that requested shutdown, 0 if none.
int shutdown_signal();
/// Lets tests and a process's own error paths request a stop.
void request_shutdown();

}  // namespace rpc::runtime
