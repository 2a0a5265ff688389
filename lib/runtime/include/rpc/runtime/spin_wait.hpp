// How a real-time thread waits between ticks: sleep (default) or spin.
//
// Sleeping (clock_nanosleep, poll with a timeout) leaves the CPU idle until the next deadline.
// On a host whose idle CPU halts (a KVM guest without a cpuidle driver: HLT) the next tick starts
// on a CPU that has to be woken, and runs slower (docs/performance.md, "Real-time
// sensor-to-command latency at 1 kHz"). Spinning keeps the CPU with the servo thread: it reads
// CLOCK_MONOTONIC (vDSO, no system call) with a pause instruction between reads until the
// deadline. The standard practice on a dedicated core, and its price: that whole core. At
// SCHED_FIFO nothing of a lower priority runs there any more (the kernel's per-CPU threads only
// through the fair server, 50 ms per second), so it is allowed only on a pinned CPU
// (`realtime: {priority: P, cpus: "N", wait: spin}` in a launch file, `--rt-wait spin` with
// `--cpus` for a process); production keeps that core out of everything else (isolcpus).
// Real-time safety: no allocation, no system call in spin_until_ns; the checking variant makes
// exactly the calls its `check` makes; spin_wait_until_ns adds the four of its window.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string_view>

#include "rpc/runtime/clock.hpp"

namespace rpc::runtime {

enum class WaitMode { kSleep, kSpin };

inline const char* to_string(WaitMode m) { return m == WaitMode::kSpin ? "spin" : "sleep"; }

/// "sleep" or "spin"; false for anything else (`*out` unchanged).
inline bool parse_wait_mode(std::string_view s, WaitMode* out) {
  if (s == "sleep") *out = WaitMode::kSleep;
  else if (s == "spin") *out = WaitMode::kSpin;
  else return false;
  return true;
}

/// One busy-wait step: tells the core (and a hypervisor's pause-loop exiting) that this is a spin.
inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield" ::: "memory");
#endif
}

/// Spins until CLOCK_MONOTONIC reaches `deadline_ns`. Returns the last reading (>= deadline_ns).
inline int64_t spin_until_ns(int64_t deadline_ns) {
  int64_t now = mono_ns();
  while (now < deadline_ns) {
    cpu_relax();
    now = mono_ns();
  }
  return now;
}

/// Spins until `deadline_ns`, calling `check()` (a non-blocking look for input: a bus's
/// handle(0), a zero-timeout poll) every `check_every_ns`; returns at once with check()'s result
/// when it is not 0, else 0 at the deadline.
template <class Check>
int spin_until_ns(int64_t deadline_ns, int64_t check_every_ns, Check&& check) {
  int64_t now = mono_ns();
  int64_t next_check = now + check_every_ns;
  while (now < deadline_ns) {
    if (now >= next_check) {
      if (const int r = check(); r != 0) return r;
      next_check = mono_ns() + check_every_ns;
    }
    cpu_relax();
    now = mono_ns();
  }
  return 0;
}

/// How often a spinning host looks for input (its sockets) while it waits: a message that arrives
/// between two ticks is handled at most this late (sleeping, it wakes the host at once).
constexpr int64_t kSpinCheckNs = 20000;

/// The kernel's real-time budget: with RT throttling on (the default, sched_rt_runtime_us 950000
/// of 1000000) SCHED_FIFO threads that never sleep are stopped for 50 ms every second (measured
/// here: 950 ticks/s at 1 kHz, a deadline miss a second). Sleeping part of each wait to stay under
/// it gives the gain back (a halt of 100 µs costs as much as a whole idle period). So a spin wait
/// spends its first part at the normal priority (NormalPriorityWindow): still spinning, so the CPU
/// never idles, but outside the real-time budget, and whatever else needs this CPU (its per-CPU
/// kernel threads) runs then; the rest it spins at its real-time priority. The window is
/// kSpinWindowShare of the wait, at least kSpinWindowMinNs; waits of kSpinWindowMinNs +
/// kSpinMinRtNs or less spin at the real-time priority throughout (the window must not come just
/// before the deadline). At 1 kHz with a 100 µs tick: 150 µs of the 900 µs wait at the normal
/// priority, the CPU ~85 % real time.
constexpr int64_t kSpinWindowMinNs = 100000;
constexpr int64_t kSpinMinRtNs = 200000;
constexpr double kSpinWindowShare = 1.0 / 6.0;

/// The normal-priority window of a spin wait of `remaining_ns` (0: none).
inline int64_t spin_window_ns(int64_t remaining_ns) {
  if (remaining_ns <= kSpinWindowMinNs + kSpinMinRtNs) return 0;
  return std::max(kSpinWindowMinNs, static_cast<int64_t>(static_cast<double>(remaining_ns) * kSpinWindowShare));
}

/// While alive, the calling thread runs at SCHED_OTHER when it was SCHED_FIFO or SCHED_RR (a
/// no-op otherwise); the destructor restores the policy and priority. Two system calls each way.
class NormalPriorityWindow {
 public:
  NormalPriorityWindow();
  ~NormalPriorityWindow();
  NormalPriorityWindow(const NormalPriorityWindow&) = delete;
  NormalPriorityWindow& operator=(const NormalPriorityWindow&) = delete;

 private:
  int policy_ = -1;
  int priority_ = 0;
  bool lowered_ = false;
};

/// A host's spin wait: the window (spin_window_ns) at the normal priority, then the real-time
/// priority to `deadline_ns`, spinning throughout and calling `check()` every kSpinCheckNs (see
/// spin_until_ns). Returns check()'s result when not 0, else 0 at the deadline.
template <class Check>
int spin_wait_until_ns(int64_t deadline_ns, Check&& check) {
  const int64_t now = mono_ns();
  if (const int64_t window = spin_window_ns(deadline_ns - now); window > 0) {
    NormalPriorityWindow normal;
    if (const int r = spin_until_ns(now + window, kSpinCheckNs, check); r != 0) return r;
  }
  return spin_until_ns(deadline_ns, kSpinCheckNs, check);
}

}  // namespace rpc::runtime
