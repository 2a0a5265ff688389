// Helpers for tests that start real processes and talk real udpm LCM.
#pragma once

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace rpc::test {

/// A udpm URL on loopback with a port of its own, so concurrently running
/// tests never hear each other.
/// Runs `cmd` through the shell; its stdout, and its exit code in `*code` (-1 if it did not exit).
inline std::string run_capture(const std::string& cmd, int* code) {
  std::string out;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return out;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof(buf), p)) > 0) out.append(buf, n);
  const int st = ::pclose(p);
  *code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return out;
}

inline std::string unique_udpm_url(int salt) {
  const int port = 20000 + (static_cast<int>(::getpid()) * 7 + salt * 131) % 30000;
  return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0";
}

inline std::string test_bin(const std::string& name) {
  const char* d = std::getenv("RPC_TEST_BIN_DIR");
  return (d != nullptr ? std::string(d) : std::string(RPC_BINARY_DIR) + "/tests") + "/" + name;
}

inline std::string bin(const std::string& name) {
  const char* d = std::getenv("RPC_BIN_DIR");
  return (d != nullptr ? std::string(d) : std::string(RPC_BINARY_DIR) + "/bin") + "/" + name;
}

/// Starts `argv[0]` with the given arguments; returns its pid (or -1).
inline pid_t spawn(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return -1;
  return pid;
}

/// Waits up to `timeout_s` for `pid`; returns the raw wait status or -1 on timeout.
inline int wait_for(pid_t pid, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) return status;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return -1;
}

inline void kill_and_reap(pid_t pid) {
  if (pid <= 0) return;
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
}

}  // namespace rpc::test
