// LcmBus between real processes: latest-value and timeout semantics on memq:// (liblcm) and on
// real udpm between two processes; lcm-logger records a run that decodes to our types.
#include <gtest/gtest.h>

#include <lcm/lcm-cpp.hpp>

#include <cstdio>

#include "rpc/operator_command_t.hpp"
#include "rpc/runtime/clock.hpp"
#include "../runtime/test_helpers.hpp"
#include "rpc/bus/lcm_bus.hpp"
#include "rpc/bus/typed.hpp"
#include "rpc/sensors_t.hpp"

using rpc::bus::LcmBus;

namespace {
rpc::sensors_t sensors(int64_t seq) {
  rpc::sensors_t m{};
  m.seq = seq;
  m.utime = seq * 1000;
  m.num_joints = 1;
  m.q = {0.1 * static_cast<double>(seq)};
  m.qd = {0.0};
  m.tau = {0.0};
  m.num_feet = 0;
  return m;
}
}  // namespace

TEST(LcmBus, LatestKeepsNewestAndCountsSeqGaps) {
  LcmBus node("memq://");
  auto latest_p = rpc::bus::subscribe_latest<rpc::sensors_t>(node, "SENSORS");
  auto& latest = *latest_p;
  EXPECT_FALSE(latest.has());
  EXPECT_EQ(latest.seq(), -1);
  for (int64_t s : {1, 2, 3, 6, 7}) rpc::bus::publish(node, "SENSORS", sensors(s));  // 4 and 5 lost
  EXPECT_EQ(node.handle(0), 5);
  ASSERT_TRUE(latest.has());
  EXPECT_EQ(latest.seq(), 7);
  EXPECT_DOUBLE_EQ(latest.get().q[0], 0.7);
  EXPECT_EQ(latest.count(), 5);
  EXPECT_EQ(latest.dropped(), 2);
  EXPECT_TRUE(latest.fresh());
  latest.consume();
  EXPECT_FALSE(latest.fresh());
  // A publisher restart (seq going back) re-anchors without counting drops.
  rpc::bus::publish(node, "SENSORS", sensors(1));
  node.handle(0);
  EXPECT_EQ(latest.dropped(), 2);
  EXPECT_EQ(latest.seq(), 1);
}

TEST(LcmBus, AgeGrowsWithoutMessages) {
  LcmBus node("memq://");
  auto latest_p = rpc::bus::subscribe_latest<rpc::sensors_t>(node, "SENSORS");
  auto& latest = *latest_p;
  EXPECT_GT(latest.age_us(rpc::runtime::mono_us()), 1000000000LL);
  rpc::bus::publish(node, "SENSORS", sensors(1));
  node.handle(0);
  const int64_t t = rpc::runtime::mono_us();
  EXPECT_LT(latest.age_us(t), 100000);
  EXPECT_GE(latest.age_us(t + 50000), 50000);
}

TEST(LcmBus, HandleTimeoutReturnsZeroWhenIdle) {
  LcmBus node("memq://");
  auto latest = rpc::bus::subscribe_latest<rpc::sensors_t>(node, "SENSORS");
  const int64_t t0 = rpc::runtime::mono_us();
  EXPECT_EQ(node.handle(30000), 0);
  EXPECT_GE(rpc::runtime::mono_us() - t0, 25000);
  EXPECT_EQ(node.handle(0), 0);
}

TEST(LcmBus, TypedCallbackSeesChannelAndOnlyItsChannel) {
  LcmBus node("memq://");
  int got = 0;
  std::string cmd;
  rpc::bus::subscribe<rpc::operator_command_t>(node, "OPERATOR", [&](const rpc::operator_command_t& m,
                                                                     const rpc::bus::RawMessage& rx) {
    ++got;
    cmd = m.command;
    EXPECT_EQ(rx.channel, "OPERATOR");
  });
  rpc::operator_command_t m{};
  m.command = "walk-forward";
  m.num_values = 0;
  rpc::bus::publish(node, "OPERATOR", m);
  rpc::bus::publish(node, "OPERATOR_OTHER", m);
  node.handle(0);
  EXPECT_EQ(got, 1);
  EXPECT_EQ(cmd, "walk-forward");
}

TEST(LcmBus, BadUrlFailsWithClearError) {
  try {
    LcmBus node("bogus://nothing");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bogus://nothing"), std::string::npos);
  }
}

// Real udpm between two processes: 300 messages at 500 Hz, every 10th skipped
// by the publisher; the subscriber must count exactly those 30 as dropped.
TEST(LcmBusUdpm, TwoProcessesLatestAndDrops) {
  const std::string url = rpc::test::unique_udpm_url(1);
  LcmBus node(url);
  auto latest_p = rpc::bus::subscribe_latest<rpc::sensors_t>(node, "SENSORS_T");
  auto& latest = *latest_p;
  const pid_t pub = rpc::test::spawn(
      {rpc::test::test_bin("rpc_test_publisher"), url, "SENSORS_T", "300", "500", "10"});
  ASSERT_GT(pub, 0);
  const int64_t deadline = rpc::runtime::mono_us() + 10000000;
  while (latest.seq() < 299 && rpc::runtime::mono_us() < deadline) node.handle(50000);
  const int status = rpc::test::wait_for(pub, 5.0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_EQ(latest.seq(), 299);
  EXPECT_EQ(latest.count(), 300 - 30);
  EXPECT_EQ(latest.dropped(), 29);  // seq 10..290 skipped; 300 is the last one and skipped too
  EXPECT_EQ(latest.get().num_joints, 27);
}

// lcm-logger (the real tool) records a run; lcm::LogFile reads it back and the
// events decode to rpc::sensors_t with the published seq values.
TEST(LcmBusUdpm, LcmLoggerRecordsDecodableEvents) {
  const std::string url = rpc::test::unique_udpm_url(2);
  const std::string log = testing::TempDir() + "/rpc_test_log.lcm";
  std::remove(log.c_str());
  const pid_t logger = rpc::test::spawn({"/usr/bin/lcm-logger", "-q", "-f", "--lcm-url=" + url, log});
  ASSERT_GT(logger, 0);
  usleep(300000);  // let the logger join the group
  const pid_t pub = rpc::test::spawn(
      {rpc::test::test_bin("rpc_test_publisher"), url, "SENSORS", "100", "200", "0"});
  ASSERT_GT(pub, 0);
  const int st = rpc::test::wait_for(pub, 10.0);
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0);
  usleep(300000);
  ::kill(logger, SIGINT);
  ASSERT_NE(rpc::test::wait_for(logger, 5.0), -1);

  lcm::LogFile file(log, "r");
  ASSERT_TRUE(file.good());
  int events = 0;
  int64_t last_seq = 0;
  while (const lcm::LogEvent* ev = file.readNextEvent()) {
    if (ev->channel != "SENSORS") continue;
    rpc::sensors_t m{};
    ASSERT_EQ(m.decode(ev->data, 0, ev->datalen), ev->datalen);
    EXPECT_EQ(m.seq, last_seq + 1);
    last_seq = m.seq;
    ++events;
  }
  EXPECT_EQ(events, 100);
  std::remove(log.c_str());
}
