// rpc::bus: LcmBus interoperates with liblcm in both directions (small and fragmented messages),
// survives any datagram (counted per reason), validates typed payloads before decoding, and the
// MemoryBus delivers in publication order (nested publications included) and mirrors; the
// AsyncPublisher (the mirror's sender thread) keeps order, loses nothing it accepted, never
// blocks or allocates on the publishing thread, and counts what a full queue refused.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <lcm/lcm.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <cstring>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "../runtime/test_helpers.hpp"
#include "alloc_counter.hpp"
#include "rpc/bus/async_publisher.hpp"
#include "rpc/bus/lcm_bus.hpp"
#include "rpc/bus/lcm_wire.hpp"
#include "rpc/bus/memory_bus.hpp"
#include "rpc/bus/typed.hpp"
#include "rpc/estop_t.hpp"
#include "rpc/sensors_t.hpp"

namespace {

using rpc::bus::LcmBus;
using rpc::bus::MemoryBus;
using rpc::bus::RawMessage;
using rpc::bus::Reject;

std::vector<uint8_t> pattern(std::size_t n, int seed) {
  std::vector<uint8_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<uint8_t>((i * 31 + static_cast<std::size_t>(seed)) & 0xff);
  return v;
}

// Pumps `bus` until `done()` or 2 s.
template <class Done>
void pump(rpc::bus::Bus& bus, Done done) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (!done() && std::chrono::steady_clock::now() < end) bus.handle(10000);
}

bool readable(int fd, int timeout_ms) {
  pollfd p{fd, POLLIN, 0};
  return ::poll(&p, 1, timeout_ms) > 0;
}

struct Received {
  std::string channel;
  std::vector<uint8_t> data;
};

TEST(LcmBus, ReceivesLiblcmSmallAndFragmentedMessages) {
  const std::string url = rpc::test::unique_udpm_url(501);
  LcmBus bus(url);
  std::vector<Received> got;
  for (const char* ch : {"SMALL", "BIG"}) {
    bus.subscribe_raw(ch, [&got](const RawMessage& m) {
      got.push_back({std::string(m.channel), std::vector<uint8_t>(m.data, m.data + m.size)});
    });
  }
  lcm_t* lcm = lcm_create(url.c_str());
  ASSERT_NE(lcm, nullptr);
  const auto small = pattern(1300, 1), big = pattern(150000, 2);  // 150 kB: 3 LC03 fragments
  lcm_publish(lcm, "IGNORED", small.data(), static_cast<unsigned>(small.size()));
  lcm_publish(lcm, "SMALL", small.data(), static_cast<unsigned>(small.size()));
  lcm_publish(lcm, "BIG", big.data(), static_cast<unsigned>(big.size()));
  pump(bus, [&] { return got.size() >= 2; });
  lcm_destroy(lcm);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].channel, "SMALL");
  EXPECT_EQ(got[0].data, small);
  EXPECT_EQ(got[1].channel, "BIG");
  EXPECT_EQ(got[1].data, big);
  EXPECT_EQ(bus.stats().total_rejected(), 0);
}

struct LiblcmSink {
  std::vector<Received> got;
  static void on(const lcm_recv_buf_t* rb, const char* ch, void* user) {
    auto* self = static_cast<LiblcmSink*>(user);
    const auto* d = static_cast<const uint8_t*>(rb->data);
    self->got.push_back({ch, std::vector<uint8_t>(d, d + rb->data_size)});
  }
};

TEST(LcmBus, LiblcmReceivesOurSmallAndFragmentedMessages) {
  const std::string url = rpc::test::unique_udpm_url(502);
  // liblcm's default 208 kB socket buffer holds only three 64 kB fragments: size it.
  lcm_t* lcm = lcm_create((url + "&recv_buf_size=4194304").c_str());
  ASSERT_NE(lcm, nullptr);
  LiblcmSink sink;
  lcm_subscribe(lcm, "OURS.*", &LiblcmSink::on, &sink);
  LcmBus bus(url);
  const auto small = pattern(900, 3), big = pattern(200000, 4);
  ASSERT_TRUE(bus.publish_raw("OURS_SMALL", small.data(), static_cast<int>(small.size())));
  ASSERT_TRUE(bus.publish_raw("OURS_BIG", big.data(), static_cast<int>(big.size())));
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (sink.got.size() < 2 && std::chrono::steady_clock::now() < end) lcm_handle_timeout(lcm, 20);
  lcm_destroy(lcm);
  ASSERT_EQ(sink.got.size(), 2u);
  EXPECT_EQ(sink.got[0].channel, "OURS_SMALL");
  EXPECT_EQ(sink.got[0].data, small);
  EXPECT_EQ(sink.got[1].channel, "OURS_BIG");
  EXPECT_EQ(sink.got[1].data, big);
}

// Sends raw datagrams to the group (as a stray or hostile publisher would).
class RawSender {
 public:
  explicit RawSender(const std::string& url) {
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    const unsigned char loop = 1;
    ::setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof(loop));
    dest_.sin_family = AF_INET;
    const auto colon = url.rfind(':');
    dest_.sin_port = htons(static_cast<uint16_t>(std::stoi(url.substr(colon + 1))));
    inet_pton(AF_INET, "239.255.76.67", &dest_.sin_addr);
  }
  ~RawSender() { ::close(fd_); }
  void send(const std::vector<uint8_t>& d) {
    ::sendto(fd_, d.data(), d.size(), 0, reinterpret_cast<const sockaddr*>(&dest_), sizeof(dest_));
  }

 private:
  int fd_;
  sockaddr_in dest_{};
};

std::vector<uint8_t> short_datagram(const std::string& ch, const std::vector<uint8_t>& payload) {
  std::vector<uint8_t> d(8);
  rpc::bus::wire::write_u32(d.data(), rpc::bus::wire::kMagicShort);
  d.insert(d.end(), ch.begin(), ch.end());
  d.push_back(0);
  d.insert(d.end(), payload.begin(), payload.end());
  return d;
}

TEST(LcmBus, AnyDatagramIsRejectedAndCountedNeverACrash) {
  const std::string url = rpc::test::unique_udpm_url(503);
  LcmBus bus(url);
  int good = 0;
  rpc::bus::subscribe<rpc::estop_t>(bus, "ESTOP", [&good](const rpc::estop_t& e) { good += e.engaged ? 1 : 0; });
  RawSender tx(url);
  std::mt19937 rng(11);
  int sent = 0;
  for (int i = 0; i < 3000; ++i) {
    std::vector<uint8_t> d(rng() % 1500);
    for (auto& b : d) b = static_cast<uint8_t>(rng());
    if (i % 3 == 1 && d.size() >= 20) rpc::bus::wire::write_u32(d.data(), rpc::bus::wire::kMagicFragment);
    if (i % 3 == 2 && d.size() >= 8) rpc::bus::wire::write_u32(d.data(), rpc::bus::wire::kMagicShort);
    tx.send(d);
    ++sent;
    if (i % 200 == 0) bus.handle(0);
  }
  // A datagram on our channel whose payload is garbage, a bad string, the wrong type.
  tx.send(short_datagram("ESTOP", pattern(40, 5)));
  rpc::estop_t e{};
  e.engaged = true;
  e.source = "test";
  std::vector<uint8_t> enc(static_cast<std::size_t>(e.getEncodedSize()));
  e.encode(enc.data(), 0, static_cast<int>(enc.size()));
  auto bad_string = enc;
  bad_string[25] = 0x7f;  // string length far beyond the datagram
  tx.send(short_datagram("ESTOP", bad_string));
  rpc::sensors_t s{};
  std::vector<uint8_t> other(static_cast<std::size_t>(s.getEncodedSize()));
  s.encode(other.data(), 0, static_cast<int>(other.size()));
  tx.send(short_datagram("ESTOP", other));
  tx.send(short_datagram("ESTOP", enc));  // and finally a valid one
  pump(bus, [&] { return good == 1; });
  EXPECT_EQ(good, 1);
  const auto& est = bus.stats().channel("ESTOP");
  EXPECT_EQ(est.rejected[static_cast<std::size_t>(Reject::kMalformed)], 1) << "the bad string";
  EXPECT_EQ(est.rejected[static_cast<std::size_t>(Reject::kFingerprint)], 2) << "garbage and a sensors_t";
  const auto& tr = bus.stats().transport();
  EXPECT_GT(tr.rejected[static_cast<std::size_t>(Reject::kNotLcm)], 900) << "random bodies and bad headers";
  std::printf("[bus] %d junk datagrams: %lld not-LCM, %lld bad fragments, %lld too large\n", sent,
              static_cast<long long>(tr.rejected[static_cast<std::size_t>(Reject::kNotLcm)]),
              static_cast<long long>(tr.rejected[static_cast<std::size_t>(Reject::kBadFragment)]),
              static_cast<long long>(tr.rejected[static_cast<std::size_t>(Reject::kTooLarge)]));
}

// The kernel socket filter: datagrams of channels nobody here reads never wake the process (the
// servo path's wake-ups); the wanted channel, fragments and junk still arrive (the junk counted).
TEST(LcmBus, OtherChannelsNeverWakeTheProcess) {
  const std::string url = rpc::test::unique_udpm_url(507);
  LcmBus rx(url);
  rpc::bus::LcmBusOptions off;
  off.kernel_filter = false;
  LcmBus unfiltered(url, off);
  LcmBus tx(url);
  std::vector<std::string> got;
  rx.subscribe_raw("STATE", [&got](const RawMessage& m) { got.emplace_back(m.channel); });
  unfiltered.subscribe_raw("STATE", [](const RawMessage&) {});
  EXPECT_EQ(rx.kernel_filter_channels(), 1);
  EXPECT_EQ(unfiltered.kernel_filter_channels(), -1);
  const auto d = pattern(600, 2);
  // Prefixes, extensions and other channels of the same group.
  for (const char* ch : {"SENSORS", "GROUND_TRUTH", "STAT", "STATE_SIMPLE", "STATEX", "state"}) {
    tx.publish_raw(ch, d.data(), static_cast<int>(d.size()));
  }
  EXPECT_TRUE(readable(unfiltered.fileno(), 200)) << "without the filter they all arrive";
  EXPECT_FALSE(readable(rx.fileno(), 100)) << "with it, none wakes the process";
  tx.publish_raw("STATE", d.data(), static_cast<int>(d.size()));
  const auto big = pattern(200000, 3);  // fragmented: passes, reassembled in the bus
  tx.publish_raw("STATE", big.data(), static_cast<int>(big.size()));
  tx.publish_raw("OTHER_BIG", big.data(), static_cast<int>(big.size()));
  RawSender junk(url);
  junk.send(pattern(5, 9));                            // too short for a header
  junk.send(pattern(300, 4));                          // not LCM
  junk.send({'L', 'C', '0', '2', 0, 0, 0, 1, 'S'});    // LC02, truncated before any channel's NUL
  pump(rx, [&] { return got.size() >= 2 && rx.stats().transport().total_rejected() >= 2; });
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0], "STATE");
  EXPECT_EQ(got[1], "STATE");
  EXPECT_EQ(rx.stats().transport().rejected[static_cast<std::size_t>(Reject::kNotLcm)], 2)
      << "junk that is not an LC02 message of another channel reaches the bus and is counted";
  // The LC02 datagram that names none of rx's channels is for whoever reads everything (a bus
  // without the filter, a wildcard subscriber such as the supervisor's observer).
  pump(unfiltered, [&] { return unfiltered.stats().transport().total_rejected() >= 3; });
  EXPECT_EQ(unfiltered.stats().transport().rejected[static_cast<std::size_t>(Reject::kNotLcm)], 3);
  // A wildcard subscription (tools, the in-process mirror) lifts the filter.
  rx.subscribe_raw("", [](const RawMessage&) {});
  EXPECT_EQ(rx.kernel_filter_channels(), -1);
  rx.handle(0);
  tx.publish_raw("SENSORS", d.data(), static_cast<int>(d.size()));
  EXPECT_TRUE(readable(rx.fileno(), 200));
}

TEST(LcmBus, HandlerExceptionsAreCountedAndStopThere) {
  const std::string url = rpc::test::unique_udpm_url(504);
  LcmBus bus(url);
  int calls = 0;
  bus.subscribe_raw("THROWS", [&calls](const RawMessage&) {
    ++calls;
    throw std::runtime_error("boom");
  });
  const auto d = pattern(10, 1);
  bus.publish_raw("THROWS", d.data(), 10);
  bus.publish_raw("THROWS", d.data(), 10);
  pump(bus, [&] { return calls == 2; });
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(bus.stats().channel("THROWS").rejected[static_cast<std::size_t>(Reject::kHandler)], 2);
}

TEST(LcmBus, OwnMessagesCanBeFilteredOut) {
  const std::string url = rpc::test::unique_udpm_url(505);
  rpc::bus::LcmBusOptions quiet;
  quiet.deliver_own = false;
  LcmBus mirror(url, quiet), other(url);
  int heard_by_mirror = 0, heard_by_other = 0;
  mirror.subscribe_raw("X", [&](const RawMessage&) { ++heard_by_mirror; });
  other.subscribe_raw("X", [&](const RawMessage&) { ++heard_by_other; });
  const auto d = pattern(10, 1);
  mirror.publish_raw("X", d.data(), 10);  // heard by other only
  other.publish_raw("X", d.data(), 10);   // heard by both (other hears itself, as liblcm)
  pump(other, [&] { return heard_by_other == 2; });
  pump(mirror, [&] { return heard_by_mirror == 1; });
  mirror.handle(50000);
  EXPECT_EQ(heard_by_other, 2);
  EXPECT_EQ(heard_by_mirror, 1);
  // A mirror takes every channel: its own datagrams are dropped in the kernel, not read back.
  mirror.subscribe_raw("", [](const RawMessage&) {});
  mirror.handle(0);
  for (int i = 0; i < 20; ++i) mirror.publish_raw("Y", d.data(), 10);
  EXPECT_FALSE(readable(mirror.fileno(), 100)) << "the mirror's own publications never wake it";
  other.publish_raw("Y", d.data(), 10);
  EXPECT_TRUE(readable(mirror.fileno(), 500)) << "everyone else's still do";
}

TEST(LcmBus, BadUrlsNameTheProblem) {
  auto err = [](const std::string& url) {
    try {
      LcmBus b(url);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(err("udpm://10.0.0.1:7667?ttl=0"), "LCM URL 'udpm://10.0.0.1:7667?ttl=0': '10.0.0.1' is not a multicast address");
  EXPECT_EQ(err("udpm://239.255.76.67:7667?tll=0"),
            "LCM URL 'udpm://239.255.76.67:7667?tll=0': unknown option 'tll' (ttl, recv_buf_size)");
}

TEST(MemoryBus, DeliversInPublicationOrderIncludingNestedPublications) {
  MemoryBus bus;
  std::vector<std::string> order;
  const auto d = pattern(4, 0);
  bus.subscribe_raw("A", [&](const RawMessage&) {
    order.push_back("A");
    bus.publish_raw("B", d.data(), 4);
    bus.publish_raw("C", d.data(), 4);
  });
  bus.subscribe_raw("B", [&](const RawMessage&) {
    order.push_back("B");
    bus.publish_raw("D", d.data(), 4);
  });
  bus.subscribe_raw("C", [&](const RawMessage&) { order.push_back("C"); });
  bus.subscribe_raw("D", [&](const RawMessage&) { order.push_back("D"); });
  bus.publish_raw("A", d.data(), 4);
  bus.publish_raw("C", d.data(), 4);
  EXPECT_EQ(bus.handle(0), 5);
  EXPECT_EQ(order, (std::vector<std::string>{"A", "C", "B", "C", "D"}));
}

TEST(MemoryBus, MirrorsOntoLcmAndInjectedMessagesAreNotMirrored) {
  const std::string url = rpc::test::unique_udpm_url(506);
  rpc::bus::LcmBusOptions quiet;
  quiet.deliver_own = false;
  LcmBus lcm(url, quiet), observer(url);
  MemoryBus bus(&lcm);
  int outside = 0, inside = 0;
  observer.subscribe_raw("", [&](const RawMessage&) { ++outside; });
  bus.subscribe_raw("M", [&](const RawMessage&) { ++inside; });
  const auto d = pattern(100, 1);
  bus.publish_raw("M", d.data(), 100);
  bus.inject("M", d.data(), 100);
  bus.handle(0);
  pump(observer, [&] { return outside >= 1; });
  observer.handle(50000);
  EXPECT_EQ(inside, 2);
  EXPECT_EQ(outside, 1);
}

TEST(MemoryBus, TypedRoundTripAndRingGrowth) {
  MemoryBus bus;
  std::vector<int64_t> seqs;
  rpc::bus::subscribe<rpc::sensors_t>(bus, "SENSORS", [&](const rpc::sensors_t& s) { seqs.push_back(s.seq); });
  rpc::sensors_t s{};
  s.num_joints = 3;
  s.q = s.qd = s.tau = {1, 2, 3};
  s.num_feet = 0;
  for (int i = 0; i < 500; ++i) {  // beyond the initial ring of 64 slots
    s.seq = i;
    rpc::bus::publish(bus, "SENSORS", s);
  }
  bus.handle(0);
  ASSERT_EQ(seqs.size(), 500u);
  for (int i = 0; i < 500; ++i) EXPECT_EQ(seqs[static_cast<std::size_t>(i)], i);
}

// A target that records what it is sent, and can be made to stall (a slow socket).
class RecordingBus final : public rpc::bus::Bus {
 public:
  bool publish_raw(std::string_view channel, const uint8_t* data, int size) override {
    while (stall.load()) std::this_thread::sleep_for(std::chrono::microseconds(100));
    std::lock_guard<std::mutex> l(mu);
    got.push_back(Received{std::string(channel), std::vector<uint8_t>(data, data + size)});
    return true;
  }
  int handle(int64_t) override { return 0; }
  std::string url() const override { return "recording://"; }
  std::size_t count() {
    std::lock_guard<std::mutex> l(mu);
    return got.size();
  }
  std::atomic<bool> stall{false};
  std::mutex mu;
  std::vector<Received> got;
};

TEST(AsyncPublisher, SendsEverythingInOrderWithoutAllocatingOnThePublisher) {
  RecordingBus target;
  rpc::bus::AsyncPublisher pub(target, 1 << 16);
  const int n = 20000;
  std::size_t allocations = 0;
  int accepted = 0;
  for (int i = 0; i < n; ++i) {
    const auto d = pattern(static_cast<std::size_t>(i % 1500), i);
    const std::string ch = "CH" + std::to_string(i % 7);
    rpc::test::AllocGuard g;
    if (pub.publish_raw(ch, d.data(), static_cast<int>(d.size()))) {
      ++accepted;
    } else {
      std::this_thread::sleep_for(std::chrono::microseconds(200));  // let the sender catch up
      --i;
    }
    allocations += g.count();
  }
  pub.close();
  EXPECT_EQ(allocations, 0u) << "publish_raw allocated";
  ASSERT_EQ(accepted, n);
  ASSERT_EQ(target.got.size(), static_cast<std::size_t>(n)) << "close() sends everything accepted";
  EXPECT_EQ(pub.sent(), n);
  for (int i = 0; i < n; ++i) {
    const auto& r = target.got[static_cast<std::size_t>(i)];
    ASSERT_EQ(r.channel, "CH" + std::to_string(i % 7)) << "message " << i;
    ASSERT_EQ(r.data, pattern(static_cast<std::size_t>(i % 1500), i)) << "message " << i;
  }
}

TEST(AsyncPublisher, AFullQueueDropsAndCountsButNeverBlocks) {
  RecordingBus target;
  target.stall = true;  // the sender is stuck in its first send
  rpc::bus::AsyncPublisher pub(target, 4096);
  const auto d = pattern(1000, 3);
  int accepted = 0, refused = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 100; ++i) (pub.publish_raw("X", d.data(), 1000) ? accepted : refused)++;
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GT(refused, 90);
  EXPECT_EQ(pub.dropped(), refused);
  EXPECT_LT(ms, 1000.0) << "publish_raw waited for the stalled sender";  // (it would wait forever)
  target.stall = false;
  pub.close();
  EXPECT_EQ(target.count(), static_cast<std::size_t>(accepted));
}

TEST(AsyncPublisher, MirrorOfAMemoryBusReachesLcm) {
  const std::string url = rpc::test::unique_udpm_url(507);
  rpc::bus::LcmBusOptions quiet;
  quiet.deliver_own = false;
  LcmBus lcm(url, quiet), observer(url);
  rpc::bus::AsyncPublisher sender(lcm);
  MemoryBus bus(&sender);
  std::vector<int> seen;
  observer.subscribe_raw("M", [&](const RawMessage& m) { seen.push_back(m.data[0]); });
  for (int i = 0; i < 50; ++i) {
    const uint8_t b = static_cast<uint8_t>(i);
    bus.publish_raw("M", &b, 1);
  }
  bus.handle(0);
  sender.flush();
  pump(observer, [&] { return seen.size() >= 50; });
  ASSERT_EQ(seen.size(), 50u);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(seen[static_cast<std::size_t>(i)], i);
}

}  // namespace
