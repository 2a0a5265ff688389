#include "process_group.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "rpc/process_status_t.hpp"
#include "rpc/runtime/clock.hpp"
#include "rpc/runtime/shutdown.hpp"

extern char** environ;

namespace rpc::supervisor {

using rpc::runtime::mono_us;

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

bool ProcessGroup::spawn(Child& c) {
  const ProcessSpec& spec = c.spec;
  std::vector<std::string> args{spec.resolved};
  args.insert(args.end(), spec.args.begin(), spec.args.end());
  args.insert(args.end(), {"--name", spec.name});
  if (spec.rt_priority > 0) args.insert(args.end(), {"--rt-priority", std::to_string(spec.rt_priority)});
  if (!spec.cpus.empty()) args.insert(args.end(), {"--cpus", spec.cpus});
  if (spec.rt_wait == rpc::runtime::WaitMode::kSpin) args.insert(args.end(), {"--rt-wait", "spin"});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  // A pipe that closes on exec tells the parent whether exec worked (errno otherwise).
  int report[2];
  if (::pipe2(report, O_CLOEXEC) != 0) return false;
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    std::fprintf(stderr, "supervisor: cannot start '%s': fork: %s\n", spec.name.c_str(), strerror(errno));
    ::close(report[0]);
    ::close(report[1]);
    return false;
  }
  if (pid == 0) {
    // Child (async-signal-safe calls only): own process group (a terminal Ctrl-C reaches only
    // the supervisor), SIGTERM when the supervisor dies, default signal mask, then exec.
    ::close(report[0]);
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);  // the supervisor died before the prctl
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::execve(argv[0], argv.data(), environ);
    const int e = errno;
    (void)!::write(report[1], &e, sizeof(e));
    ::_exit(127);
  }
  ::close(report[1]);
  int child_errno = 0;
  const ssize_t n = ::read(report[0], &child_errno, sizeof(child_errno));
  ::close(report[0]);
  if (n == static_cast<ssize_t>(sizeof(child_errno))) {
    ::waitpid(pid, nullptr, 0);
    std::fprintf(stderr, "supervisor: cannot start '%s' (%s): %s\n", spec.name.c_str(), argv[0], strerror(child_errno));
    return false;
  }
  c.pid = pid;
  c.running = true;
  monitor_.expect(spec.name, pid);
  c.started_us = mono_us();
  c.hung = false;
  c.killed_as_hung = false;
  c.restart_at_us = -1;
  return true;
}

bool ProcessGroup::start(const ProcessSpec& spec) {
  Child c;
  c.spec = spec;
  if (!spawn(c)) return false;
  children_.push_back(c);
  std::printf("supervisor: started %-16s pid %d\n", spec.name.c_str(), c.pid);
  std::fflush(stdout);
  if (!spec.wait_ready) return true;

  const int64_t deadline = mono_us() + static_cast<int64_t>(spec.ready_timeout_s * 1e6);
  while (!monitor_.heard_from(spec.name, c.pid)) {
    int status = 0;
    if (reap(&status) >= 0) {
      std::fprintf(stderr, "supervisor: '%s' %s while starting\n", spec.name.c_str(), describe_exit(status).c_str());
      return false;
    }
    if (rpc::runtime::shutdown_requested()) return true;
    if (mono_us() > deadline) {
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

int ProcessGroup::restarts(const std::string& name) const {
  for (const auto& c : children_) {
    if (c.spec.name == name) return c.restarts;
  }
  return 0;
}

bool ProcessGroup::handle_exit(Child& c, int status) {
  const bool failed = c.killed_as_hung || !(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  const char* why = c.killed_as_hung ? "was killed as hung" : nullptr;
  const std::string what = why != nullptr ? std::string(why) : describe_exit(status);
  const bool policy = c.spec.restart == ProcessSpec::Restart::kAlways ||
                      (c.spec.restart == ProcessSpec::Restart::kOnFailure && failed);
  if (!policy || c.restarts >= c.spec.max_restarts) {
    std::fprintf(stderr, "supervisor: '%s' (pid %d) %s unexpectedly%s; stopping the rest\n", c.spec.name.c_str(),
                 c.pid, what.c_str(),
                 policy ? (" after " + std::to_string(c.restarts) + " restarts (max)").c_str() : "");
    return false;
  }
  ++c.restarts;
  const double backoff = c.spec.restart_backoff_s * std::pow(2.0, c.restarts - 1);
  c.restart_at_us = mono_us() + static_cast<int64_t>(backoff * 1e6);
  std::fprintf(stderr, "supervisor: '%s' (pid %d) %s; restart %d/%d in %.2f s\n", c.spec.name.c_str(), c.pid,
               what.c_str(), c.restarts, c.spec.max_restarts, backoff);
  return true;
}

void ProcessGroup::run_pending_restarts(int64_t now) {
  for (Child& c : children_) {
    if (c.running || c.restart_at_us < 0 || now < c.restart_at_us) continue;
    const pid_t old = c.pid;
    if (!spawn(c)) {
      c.restart_at_us = -1;
      continue;  // reported; the launch goes on without it (it stays down)
    }
    std::printf("supervisor: restarted %-14s pid %d (was %d)\n", c.spec.name.c_str(), c.pid, old);
    std::fflush(stdout);
  }
}

bool ProcessGroup::check_liveness(int64_t now) {
  for (Child& c : children_) {
    if (!c.running || !c.spec.wait_ready) continue;
    const ProcessView* v = monitor_.find(c.spec.name);
    const bool heard = v != nullptr && v->last.pid == c.pid;
    // A (re)started process has ready_timeout for its first status; then liveness.timeout.
    const int64_t since = heard ? v->last_heard_us : c.started_us;
    const double limit = heard ? c.spec.liveness_timeout_s : c.spec.ready_timeout_s;
    const double silent = static_cast<double>(now - since) * 1e-6;
    if (silent <= limit) {
      if (c.hung) {
        std::printf("supervisor: '%s' (pid %d) responds again after %.3f s\n", c.spec.name.c_str(), c.pid, silent);
        std::fflush(stdout);
        c.hung = false;
      }
      continue;
    }
    if (c.hung) continue;
    c.hung = true;
    const char* action = c.spec.on_hang == ProcessSpec::OnHang::kRestart ? "killing it (restart policy decides)"
                         : c.spec.on_hang == ProcessSpec::OnHang::kStop  ? "stopping the launch"
                                                                         : "reporting only";
    std::fprintf(stderr, "supervisor: '%s' (pid %d) is hung: no PROCESS_STATUS for %.3f s (liveness %.3f s); %s\n",
                 c.spec.name.c_str(), c.pid, silent, limit, action);
    if (c.spec.on_hang == ProcessSpec::OnHang::kStop) return false;
    if (c.spec.on_hang == ProcessSpec::OnHang::kRestart) {
      c.killed_as_hung = true;
      ::kill(-c.pid, SIGKILL);
    }
  }
  return true;
}

int ProcessGroup::watch(double duration_s) {
  const int64_t end = duration_s > 0 ? mono_us() + static_cast<int64_t>(duration_s * 1e6) : 0;
  for (;;) {
    if (rpc::runtime::shutdown_requested()) {
      std::printf("supervisor: stop requested (signal %d)\n", rpc::runtime::shutdown_signal());
      return 0;
    }
    const int64_t now = mono_us();
    if (end > 0 && now >= end) {
      std::printf("supervisor: duration of %.1f s reached\n", duration_s);
      return 0;
    }
    int status = 0;
    for (int i = reap(&status); i >= 0; i = reap(&status)) {
      Child& c = children_[static_cast<std::size_t>(i)];
      if (c.spec.scenario) {
        const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
        std::printf("supervisor: scenario '%s' %s\n", c.spec.name.c_str(), describe_exit(status).c_str());
        return ok ? 0 : 1;
      }
      if (!handle_exit(c, status)) return 1;
    }
    run_pending_restarts(now);
    if (!check_liveness(now)) return 1;
    bus_.handle(10000);
  }
}

bool ProcessGroup::stop_one(Child& c) {
  ::kill(-c.pid, SIGTERM);
  ::kill(-c.pid, SIGCONT);  // a stopped (SIGSTOP) process must run to handle it
  const int64_t deadline = mono_us() + static_cast<int64_t>(stop_timeout_s_ * 1e6);
  int status = 0;
  while (mono_us() < deadline) {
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
