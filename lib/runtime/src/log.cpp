#include "rpc/runtime/log.hpp"

#include <cstdio>
#include <cstring>

namespace rpc::runtime {
namespace {
// The process name is process-wide by nature; a fixed buffer, set once at start-up.
char g_name[64] = "rpc";

void vlog_as(const char* name, const char* level, const char* fmt, va_list ap) {
  char line[1024];
  int n = std::snprintf(line, sizeof(line), "[%s] %s", name, level);
  if (n < 0) return;
  if (n < static_cast<int>(sizeof(line))) std::vsnprintf(line + n, sizeof(line) - n, fmt, ap);
  std::fprintf(stderr, "%s\n", line);
}
void vlog(const char* level, const char* fmt, va_list ap) { vlog_as(g_name, level, fmt, ap); }
}  // namespace

Logger::Logger(const char* name) { set_name(name); }

void Logger::set_name(const char* name) {
  std::strncpy(name_, name, sizeof(name_) - 1);
  name_[sizeof(name_) - 1] = '\0';
}

void Logger::info(const char* fmt, ...) const {
  va_list ap;
  va_start(ap, fmt);
  vlog_as(name_, "", fmt, ap);
  va_end(ap);
}

void Logger::warn(const char* fmt, ...) const {
  va_list ap;
  va_start(ap, fmt);
  vlog_as(name_, "warning: ", fmt, ap);
  va_end(ap);
}

void Logger::error(const char* fmt, ...) const {
  va_list ap;
  va_start(ap, fmt);
  vlog_as(name_, "error: ", fmt, ap);
  va_end(ap);
}

void set_log_name(const char* name) {
  std::strncpy(g_name, name, sizeof(g_name) - 1);
  g_name[sizeof(g_name) - 1] = '\0';
}

void log_info(const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vlog("", fmt, ap);
  va_end(ap);
}

void log_warn(const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vlog("warning: ", fmt, ap);
  va_end(ap);
}

void log_error(const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vlog("error: ", fmt, ap);
  va_end(ap);
}

}  // namespace rpc::runtime
