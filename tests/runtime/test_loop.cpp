// RateLoop deadlines and LoopStats percentiles.
#include <gtest/gtest.h>

#include <unistd.h>

#include "alloc_counter.hpp"
#include "rpc/runtime/clock.hpp"
#include "rpc/runtime/loop_stats.hpp"
#include "rpc/runtime/rate_loop.hpp"
#include "rpc/runtime/spin_wait.hpp"

using rpc::runtime::LoopStats;
using rpc::runtime::RateLoop;

// Absolute deadlines: N ticks can never finish before N periods, and a tick
// that overruns is counted as a miss instead of shortening later periods.
TEST(RateLoop, AbsoluteDeadlinesAndMisses) {
  RateLoop loop(0.002);
  const int64_t t0 = rpc::runtime::mono_ns();
  loop.start();
  for (int i = 0; i < 50; ++i) EXPECT_TRUE(loop.wait() || i > 0);
  const int64_t elapsed = rpc::runtime::mono_ns() - t0;
  EXPECT_GE(elapsed, 50LL * 2000000 - 100000);
  const int64_t misses_before = loop.misses();
  usleep(5000);  // overrun by > 2 periods
  EXPECT_FALSE(loop.wait());
  EXPECT_EQ(loop.misses(), misses_before + 1);
  EXPECT_EQ(loop.ticks(), 51);
}

// Spinning waits never return before their deadline (nothing is asserted about how soon after),
// and the checking variant returns as soon as its check reports input.
TEST(SpinWait, NeverReturnsBeforeTheDeadline) {
  using rpc::runtime::mono_ns;
  for (int64_t lead : {0LL, 1000LL, 50000LL, 300000LL}) {
    const int64_t deadline = mono_ns() + lead;
    EXPECT_GE(rpc::runtime::spin_until_ns(deadline), deadline);
    EXPECT_GE(mono_ns(), deadline);
    int checks = 0;
    const int64_t d2 = mono_ns() + lead;
    EXPECT_EQ(rpc::runtime::spin_until_ns(d2, 10000, [&] { return ++checks, 0; }), 0);
    EXPECT_GE(mono_ns(), d2);
  }
  int checks = 0;
  const int64_t far = mono_ns() + 10000000000LL;  // 10 s: input ends the wait long before
  EXPECT_EQ(rpc::runtime::spin_until_ns(far, 10000, [&] { return ++checks == 3 ? 7 : 0; }), 7);
  EXPECT_EQ(checks, 3);
  EXPECT_LT(mono_ns(), far);
}

TEST(SpinWait, RateLoopSpinsToAbsoluteDeadlinesWithoutAllocating) {
  RateLoop loop(0.001, 5, rpc::runtime::WaitMode::kSpin);
  loop.start();
  loop.wait();
  rpc::test::AllocGuard allocs;
  for (int i = 0; i < 20; ++i) {
    const int64_t deadline = loop.next_deadline_ns();
    loop.wait();
    EXPECT_GE(rpc::runtime::mono_ns(), deadline);
  }
  EXPECT_EQ(allocs.count(), 0u);
  rpc::runtime::WaitMode m = rpc::runtime::WaitMode::kSleep;
  EXPECT_TRUE(rpc::runtime::parse_wait_mode("spin", &m));
  EXPECT_EQ(m, rpc::runtime::WaitMode::kSpin);
  EXPECT_FALSE(rpc::runtime::parse_wait_mode("busy", &m));
  EXPECT_EQ(m, rpc::runtime::WaitMode::kSpin);
}

TEST(RateLoop, RejectsNonPositivePeriod) { EXPECT_THROW(RateLoop(0.0), std::invalid_argument); }

TEST(LoopStats, PercentilesOverWindow) {
  LoopStats stats(100);
  for (int i = 1; i <= 100; ++i) stats.record_compute_us(static_cast<double>(i));
  rpc::runtime::ProcessStats msg;
  stats.fill(msg);
  EXPECT_NEAR(msg.compute_p50_us, 50.0, 1.0);
  EXPECT_NEAR(msg.compute_p99_us, 99.0, 1.0);
  EXPECT_DOUBLE_EQ(msg.compute_max_us, 100.0);
  EXPECT_EQ(msg.ticks, 100);
  // The window slides: 100 more samples of 1 us replace the old ones.
  for (int i = 0; i < 100; ++i) stats.record_compute_us(1.0);
  stats.fill(msg);
  EXPECT_DOUBLE_EQ(msg.compute_max_us, 1.0);
}

TEST(LoopStats, CountersAndErrorReachTheMessage) {
  LoopStats stats(10);
  stats.add_dropped(3);
  stats.add_rejected(2);
  stats.add_deadline_misses(1);
  stats.set_error("command timeout: damping");
  stats.set_state(rpc::runtime::ProcessState::kDegraded);
  rpc::runtime::ProcessStats msg;
  stats.fill(msg);
  EXPECT_EQ(msg.dropped, 3);
  EXPECT_EQ(msg.rejected, 2);
  EXPECT_EQ(msg.deadline_misses, 1);
  EXPECT_STREQ(msg.last_error, "command timeout: damping");
  EXPECT_EQ(msg.state, rpc::runtime::ProcessState::kDegraded);
}

TEST(LoopStats, TickBookkeepingDoesNotAllocate) {
  LoopStats stats(1000);
  rpc::test::AllocGuard guard;
  for (int i = 0; i < 5000; ++i) {
    stats.tick_begin();
    stats.tick_end();
    stats.add_dropped(1);
  }
  stats.set_error("an error that is copied into a fixed buffer");
  EXPECT_EQ(guard.count(), 0u);
}
