// Test helpers around a live LcmNode: pump messages until a condition holds,
// and spawn a process with its stdout/stderr in a file.
#pragma once

#include <fcntl.h>
#include <spawn.h>

#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "rpc/runtime/clock.hpp"
#include "../common/lcm_test_node.hpp"

extern char** environ;

namespace rpc::test {

/// Handles messages until `done()` is true (returns true) or `timeout_s` passes.
inline bool pump_until(rpc::test::LcmNode& node, const std::function<bool()>& done,
                       double timeout_s) {
  const int64_t end = rpc::runtime::mono_us() + static_cast<int64_t>(timeout_s * 1e6);
  while (!done()) {
    if (rpc::runtime::mono_us() >= end) return false;
    node.handle_timeout(10);
  }
  return true;
}

/// Handles messages for `seconds`.
inline void pump_for(rpc::test::LcmNode& node, double seconds) {
  pump_until(
      node, [] { return false; }, seconds);
}

/// Starts `args` with stdout and stderr appended to `log`; returns the pid or -1.
inline pid_t spawn_logged(const std::vector<std::string>& args, const std::string& log) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace rpc::test
