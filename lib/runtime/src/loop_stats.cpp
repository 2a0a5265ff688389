#include "rpc/runtime/loop_stats.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "rpc/runtime/clock.hpp"

namespace rpc::runtime {

LoopStats::LoopStats(int window)
    : ring_us_(static_cast<std::size_t>(window), 0.0), scratch_(static_cast<std::size_t>(window), 0.0) {
  if (window <= 0) throw std::invalid_argument("LoopStats: window must be > 0");
  last_fill_ns_ = mono_ns();
}

void LoopStats::tick_begin() { tick_start_ns_ = mono_ns(); }

void LoopStats::tick_end() { record_compute_us(static_cast<double>(mono_ns() - tick_start_ns_) * 1e-3); }

void LoopStats::record_compute_us(double us) {
  ring_us_[static_cast<std::size_t>(next_)] = us;
  next_ = (next_ + 1) % static_cast<int>(ring_us_.size());
  if (filled_ < static_cast<int>(ring_us_.size())) ++filled_;
  ++ticks_;
}

void LoopStats::set_error(const char* text) {
  std::strncpy(error_, text, sizeof(error_) - 1);
  error_[sizeof(error_) - 1] = '\0';
}

void LoopStats::fill(ProcessStats& msg) {
  const int64_t now = mono_ns();
  const double dt = static_cast<double>(now - last_fill_ns_) * 1e-9;
  msg.loop_rate_hz = dt > 0.0 ? static_cast<double>(ticks_ - last_fill_ticks_) / dt : 0.0;
  last_fill_ns_ = now;
  last_fill_ticks_ = ticks_;

  msg.compute_p50_us = msg.compute_p99_us = msg.compute_max_us = 0.0;
  if (filled_ > 0) {
    const auto n = static_cast<std::ptrdiff_t>(filled_);
    std::copy(ring_us_.begin(), ring_us_.begin() + n, scratch_.begin());
    auto first = scratch_.begin();
    auto last = scratch_.begin() + n;
    auto at = [&](double q) {
      auto k = static_cast<std::ptrdiff_t>(q * static_cast<double>(n - 1) + 0.5);
      std::nth_element(first, first + k, last);
      return *(first + k);
    };
    msg.compute_p50_us = at(0.50);
    msg.compute_p99_us = at(0.99);
    msg.compute_max_us = *std::max_element(first, last);
  }
  msg.utime = robot_utime_;
  msg.seq = robot_seq_;
  msg.state = state_;
  msg.ticks = ticks_;
  msg.deadline_misses = deadline_misses_;
  msg.dropped = dropped_;
  msg.rejected = rejected_;
  msg.last_error = error_;
}

}  // namespace rpc::runtime
