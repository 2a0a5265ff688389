// Minimal process log: one line per call on stderr, prefixed with the process
// name set by `set_log_name`. Not for use inside a control tick (it formats
// and writes to a file descriptor); a tick records errors in LoopStats.
#pragma once

#include <cstdarg>

namespace rpc::runtime {

/// A named log: "[name] text" lines on stderr. Each node has one, so nodes sharing a process
/// (in-process launches) still say who speaks. The name is copied into a fixed buffer.
class Logger {
 public:
  explicit Logger(const char* name = "rpc");
  void set_name(const char* name);
  const char* name() const { return name_; }
  void info(const char* fmt, ...) const __attribute__((format(printf, 2, 3)));
  void warn(const char* fmt, ...) const __attribute__((format(printf, 2, 3)));
  void error(const char* fmt, ...) const __attribute__((format(printf, 2, 3)));

 private:
  char name_[64];
};

/// Sets the prefix printed before every log line ("[sim_bridge] ..."). The
/// name is copied into a fixed buffer owned by the logger.
void set_log_name(const char* name);

void log_info(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
void log_warn(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
void log_error(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

}  // namespace rpc::runtime
