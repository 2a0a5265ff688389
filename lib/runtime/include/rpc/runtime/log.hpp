// Minimal process log: one line per call on stderr, prefixed with the process
// name set by `set_log_name`. Not for use inside a control tick (it formats
// and writes to a file descriptor); a tick records errors in LoopStats.
#pragma once

#include <cstdarg>

namespace rpc::runtime {

/// Sets the prefix printed before every log line ("[sim_bridge] ..."). The
/// name is copied into a fixed buffer owned by the logger.
void set_log_name(const char* name);

void log_info(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
void log_warn(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
void log_error(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

}  // namespace rpc::runtime
