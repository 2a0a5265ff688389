#include "rpc/runtime/rate_loop.hpp"

#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstdlib>
#include <cmath>
#include <cstring>
#include <ctime>
#include <stdexcept>

#include "rpc/runtime/clock.hpp"
#include "rpc/runtime/log.hpp"

namespace rpc::runtime {

RateLoop::RateLoop(double period_s, int max_lag_periods, WaitMode mode)
    : period_ns_(static_cast<int64_t>(std::llround(period_s * 1e9))),
      max_lag_periods_(max_lag_periods),
      mode_(mode) {
  if (!(period_s > 0.0) || period_ns_ <= 0) throw std::invalid_argument("RateLoop: period must be > 0");
}

void RateLoop::start() { next_ns_ = mono_ns() + period_ns_; }

bool RateLoop::wait() {
  if (next_ns_ == 0) start();
  const int64_t now = mono_ns();
  bool on_time = true;
  if (now > next_ns_) {
    on_time = false;
    ++misses_;
    if (now - next_ns_ > max_lag_periods_ * period_ns_) next_ns_ = now;  // re-anchor
  } else if (mode_ == WaitMode::kSpin) {
    spin_wait_until_ns(next_ns_, [] { return 0; });
  } else {
    timespec ts{};
    ts.tv_sec = static_cast<time_t>(next_ns_ / 1000000000);
    ts.tv_nsec = static_cast<long>(next_ns_ % 1000000000);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
      // A signal (e.g. SIGTERM) interrupted the sleep: return so the caller sees it.
      break;
    }
  }
  next_ns_ += period_ns_;
  ++ticks_;
  return on_time;
}

NormalPriorityWindow::NormalPriorityWindow() {
  sched_param p{};
  policy_ = sched_getscheduler(0);
  if ((policy_ != SCHED_FIFO && policy_ != SCHED_RR) || sched_getparam(0, &p) != 0) return;
  priority_ = p.sched_priority;
  sched_param normal{};
  lowered_ = sched_setscheduler(0, SCHED_OTHER, &normal) == 0;
}

NormalPriorityWindow::~NormalPriorityWindow() {
  if (!lowered_) return;
  sched_param p{};
  p.sched_priority = priority_;
  sched_setscheduler(0, policy_, &p);
}

bool try_enable_realtime(const char* process_name, int priority) {
  if (const char* off = std::getenv("RPC_NO_REALTIME"); off != nullptr && off[0] == '1') {
    log_info("%s: real-time: disabled by RPC_NO_REALTIME=1 (normal scheduling)", process_name);
    return false;
  }
  sched_param sp{};
  sp.sched_priority = priority;
  const bool fifo = sched_setscheduler(0, SCHED_FIFO, &sp) == 0;
  const int fifo_errno = errno;
  const bool locked = mlockall(MCL_CURRENT | MCL_FUTURE) == 0;
  const int lock_errno = errno;
  if (fifo && locked) {
    log_info("%s: real-time: SCHED_FIFO priority %d, memory locked", process_name, priority);
  } else {
    log_info("%s: real-time: %s%s%s%s (running with normal scheduling; timing is best effort)",
             process_name, fifo ? "SCHED_FIFO ok" : "no SCHED_FIFO: ",
             fifo ? "" : std::strerror(fifo_errno), locked ? ", mlockall ok" : ", no mlockall: ",
             locked ? "" : std::strerror(lock_errno));
  }
  return fifo && locked;
}

}  // namespace rpc::runtime
