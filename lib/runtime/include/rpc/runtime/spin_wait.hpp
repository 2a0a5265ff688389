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
// exactly the calls its `check` makes.
#pragma once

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

}  // namespace rpc::runtime
