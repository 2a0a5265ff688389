#include "process_group.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>

#include "rpc/process_status_t.hpp"
#include "rpc/runtime/clock.hpp"
#include "rpc/runtime/shutdown.hpp"

extern char** environ;

namespace rpc::supervisor {

std::string describe_exit(int status) {
  if (WIFEXITED(status)) return "exited with code " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    return "was killed by signal " + std::to_string(sig) + " (" + strsignal(sig) + ")";
  }
  return "stopped (status " + std::to_string(status) + ")";
}

ProcessGroup::ProcessGroup(rpc::bus::Bus& bus, ProcessMonitor& monitor, double stop_timeout_s)
    : bus_(bus), monitor_(monitor), stop_timeout_s_(stop_timeout_s) {}

bool ProcessGroup::start(const ProcessSpec& spec) {
  std::vector<std::string> args{spec.resolved};
  args.insert(args.end(), spec.args.begin(), spec.args.end());
  if (spec.name != "lcm-logger") args.insert(args.end(), {"--name", spec.name});
  if (spec.rt_priority > 0) args.insert(args.end(), {"--rt-priority", std::to_string(spec.rt_priority)});
  if (!spec.cpus.empty()) args.insert(args.end(), {"--cpus", spec.cpus});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK);
  posix_spawnattr_setpgroup(&attr, 0);  // own group: a terminal Ctrl-C reaches only the supervisor
  sigset_t empty;
  sigemptyset(&empty);
  posix_spawnattr_setsigmask(&attr, &empty);
  Child c;
  c.spec = spec;
  const int err = posix_spawn(&c.pid, argv[0], nullptr, &attr, argv.data(), environ);
  posix_spawnattr_destroy(&attr);
  if (err != 0) {
    std::fprintf(stderr, "supervisor: cannot start '%s' (%s): %s\n", spec.name.c_str(), argv[0], strerror(err));
    return false;
  }
  c.running = true;
  children_.push_back(c);
  std::printf("supervisor: started %-16s pid %d\n", spec.name.c_str(), c.pid);
  std::fflush(stdout);
  if (!spec.wait_ready) return true;

  const int64_t deadline = rpc::runtime::mono_us() + static_cast<int64_t>(spec.ready_timeout_s * 1e6);
  while (!monitor_.ready(spec.name)) {
    int status = 0;
    if (reap(&status) >= 0) {
      std::fprintf(stderr, "supervisor: '%s' %s while starting\n", spec.name.c_str(), describe_exit(status).c_str());
      return false;
    }
    if (rpc::runtime::shutdown_requested()) return true;
    if (rpc::runtime::mono_us() > deadline) {
      std::fprintf(stderr, "supervisor: '%s' sent no PROCESS_STATUS within %.1f s\n", spec.name.c_str(),
                   spec.ready_timeout_s);
      return false;
    }
    bus_.handle(20000);
  }
  return true;
}

int ProcessGroup::reap(int* status) {
  for (std::size_t i = 0; i < children_.size(); ++i) {
    Child& c = children_[i];
    if (!c.running) continue;
    if (::waitpid(c.pid, status, WNOHANG) == c.pid) {
      c.running = false;
      return static_cast<int>(i);
    }
  }
  return -1;
}

int ProcessGroup::watch(double duration_s) {
  const int64_t end = duration_s > 0 ? rpc::runtime::mono_us() + static_cast<int64_t>(duration_s * 1e6) : 0;
  for (;;) {
    if (rpc::runtime::shutdown_requested()) {
      std::printf("supervisor: stop requested (signal %d)\n", rpc::runtime::shutdown_signal());
      return 0;
    }
    if (end > 0 && rpc::runtime::mono_us() >= end) {
      std::printf("supervisor: duration of %.1f s reached\n", duration_s);
      return 0;
    }
    int status = 0;
    const int i = reap(&status);
    if (i >= 0) {
      const Child& c = children_[static_cast<std::size_t>(i)];
      const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
      if (c.spec.scenario) {
        std::printf("supervisor: scenario '%s' %s\n", c.spec.name.c_str(), describe_exit(status).c_str());
        return ok ? 0 : 1;
      }
      std::fprintf(stderr, "supervisor: '%s' (pid %d) %s unexpectedly; stopping the rest\n", c.spec.name.c_str(),
                   c.pid, describe_exit(status).c_str());
      return 1;
    }
    bus_.handle(20000);
  }
}

bool ProcessGroup::stop_one(Child& c) {
  ::kill(-c.pid, SIGTERM);
  const int64_t deadline = rpc::runtime::mono_us() + static_cast<int64_t>(stop_timeout_s_ * 1e6);
  int status = 0;
  while (rpc::runtime::mono_us() < deadline) {
    if (::waitpid(c.pid, &status, WNOHANG) == c.pid) {
      c.running = false;
      std::printf("supervisor: stopped %-16s (%s)\n", c.spec.name.c_str(), describe_exit(status).c_str());
      return true;
    }
    bus_.handle(5000);  // the stopping processes' last PROCESS_STATUS
  }
  std::fprintf(stderr, "supervisor: '%s' ignored SIGTERM for %.1f s; sending SIGKILL\n", c.spec.name.c_str(),
               stop_timeout_s_);
  ::kill(-c.pid, SIGKILL);
  ::waitpid(c.pid, &status, 0);
  c.running = false;
  return false;
}

int ProcessGroup::stop_all(int code) {
  for (auto it = children_.rbegin(); it != children_.rend(); ++it) {
    if (it->running) stop_one(*it);
  }
  std::printf("supervisor: all processes stopped; exit %d\n", code);
  std::fflush(stdout);
  return code;
}

}  // namespace rpc::supervisor
