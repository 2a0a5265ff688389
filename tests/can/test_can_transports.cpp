// Transport tests: software filter semantics, LoopbackCanBus delivery/overflow, UdpCanTransport
// wire format / round trip / malformed datagrams / timeouts, and CanSocket. CanSocket tests adapt
// to the kernel: without PF_CAN (this host) the constructor must fail with a clear message; with
// SocketCAN and a vcan0 interface (inside the QEMU test) real frames, filters and timeouts are
// checked.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <net/if.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstring>

#include "rpc/can/can_error.hpp"
#include "rpc/can/can_socket.hpp"
#include "rpc/can/loopback_can_bus.hpp"
#include "rpc/can/udp_can_transport.hpp"

namespace rpc::can {
namespace {

can_frame frame(canid_t id, std::uint8_t dlc, std::uint8_t fill) {
  can_frame f{};
  f.can_id = id;
  f.can_dlc = dlc;
  for (int i = 0; i < dlc; ++i) f.data[i] = static_cast<std::uint8_t>(fill + i);
  return f;
}

void expectSame(const can_frame& a, const can_frame& b) {
  EXPECT_EQ(a.can_id, b.can_id);
  ASSERT_EQ(a.can_dlc, b.can_dlc);
  EXPECT_EQ(std::memcmp(a.data, b.data, a.can_dlc), 0);
}

TEST(Filters, SocketCanSemantics) {
  EXPECT_TRUE(passesFilters({}, 0x123));
  const std::vector<can_filter> one{{0x120, 0x7F0}};
  EXPECT_TRUE(passesFilters(one, 0x123));
  EXPECT_FALSE(passesFilters(one, 0x133));
  const std::vector<can_filter> inv{{0x120 | CAN_INV_FILTER, 0x7F0}};
  EXPECT_FALSE(passesFilters(inv, 0x123));
  EXPECT_TRUE(passesFilters(inv, 0x133));
}

TEST(LoopbackCanBus, DeliversToOthersInOrderFiltersAndCountsOverflow) {
  LoopbackCanBus bus;
  auto a = bus.connect("a", 4), b = bus.connect("b", 4), c = bus.connect("c", 4);
  c->setFilters({{0x5, CAN_SFF_MASK}});
  for (int i = 0; i < 6; ++i)
    ASSERT_TRUE(a->send(frame(static_cast<canid_t>(i), 2, static_cast<std::uint8_t>(i))));
  can_frame f;
  EXPECT_FALSE(a->receive(f, 0)) << "no self-delivery";
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(b->receive(f, 0));
    EXPECT_EQ(f.can_id, static_cast<canid_t>(i));
  }
  EXPECT_FALSE(b->receive(f, 0));
  EXPECT_EQ(b->stats().rx_dropped, 2u);
  ASSERT_TRUE(c->receive(f, 0));
  EXPECT_EQ(f.can_id, 5u);
  EXPECT_EQ(c->stats().rx_filtered, 5u);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(c->receive(f, 20000));
  EXPECT_GE(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(19));
}

TEST(UdpCanTransport, WireLayoutIsLittleEndianCanFrame) {
  std::uint8_t w[16];
  UdpCanTransport::encode(frame(0x1234567 | CAN_EFF_FLAG, 3, 0xA0), w);
  const std::uint8_t want[16] = {0x67, 0x45, 0x23, 0x81, 3, 0, 0, 0,
                                 0xA0, 0xA1, 0xA2, 0,    0, 0, 0, 0};
  EXPECT_EQ(std::memcmp(w, want, 16), 0);
  can_frame f;
  ASSERT_TRUE(UdpCanTransport::decode(w, 16, f));
  expectSame(f, frame(0x1234567 | CAN_EFF_FLAG, 3, 0xA0));
  EXPECT_FALSE(UdpCanTransport::decode(w, 15, f));
  w[4] = 9;
  EXPECT_FALSE(UdpCanTransport::decode(w, 16, f));
}

TEST(UdpCanTransport, RoundTripFiltersMalformedAndTimeout) {
  UdpCanTransport a("a", 0, 0), b("b", 0, 0);
  a.setRemotePort(b.localPort());
  b.setRemotePort(a.localPort());
  for (int i = 0; i < 100; ++i) {
    ASSERT_TRUE(a.send(frame(static_cast<canid_t>(i), static_cast<std::uint8_t>(i % 9),
                             static_cast<std::uint8_t>(i))));
  }
  can_frame f;
  for (int i = 0; i < 100; ++i) {
    ASSERT_TRUE(b.receive(f, 100000)) << i;
    expectSame(f, frame(static_cast<canid_t>(i), static_cast<std::uint8_t>(i % 9),
                        static_cast<std::uint8_t>(i)));
  }
  // A datagram of the wrong size is counted, never returned.
  const int raw = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(b.localPort());
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const char junk[10] = {};
  ::sendto(raw, junk, sizeof(junk), 0, reinterpret_cast<sockaddr*>(&to), sizeof(to));
  ::close(raw);
  b.setFilters({{0x7, CAN_SFF_MASK}});
  a.send(frame(0x6, 1, 0));
  a.send(frame(0x7, 1, 0));
  ASSERT_TRUE(b.receive(f, 100000));
  EXPECT_EQ(f.can_id, 0x7u);
  EXPECT_EQ(b.stats().rx_malformed, 1u);
  EXPECT_EQ(b.stats().rx_filtered, 1u);
  EXPECT_EQ(b.stats().rx_frames, 101u);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(b.receive(f, 20000));
  const auto waited = std::chrono::steady_clock::now() - t0;
  EXPECT_GE(waited, std::chrono::milliseconds(19));
  EXPECT_LT(waited, std::chrono::milliseconds(500));
}

bool haveVcan0() { return CanSocket::kernelSupportsCan() && if_nametoindex("vcan0") != 0; }

TEST(CanSocket, ClearErrorWithoutKernelSupportOrInterface) {
  try {
    CanSocket s(CanSocket::kernelSupportsCan() ? "nosuchcan9" : "vcan0");
    FAIL() << "constructor must throw";
  } catch (const CanError& e) {
    const std::string msg = e.what();
    if (CanSocket::kernelSupportsCan()) {
      EXPECT_NE(msg.find("CanSocket(nosuchcan9): no such interface"), std::string::npos) << msg;
    } else {
      EXPECT_NE(msg.find("CanSocket(vcan0): socket(PF_CAN, SOCK_RAW, CAN_RAW) failed"),
                std::string::npos)
          << msg;
      EXPECT_NE(msg.find("no SocketCAN support"), std::string::npos) << msg;
    }
  }
}

TEST(CanSocket, VcanFramesFiltersAndTimeout) {
  if (!haveVcan0()) GTEST_SKIP() << "no SocketCAN vcan0 on this kernel (runs inside the QEMU test)";
  CanSocket tx("vcan0"), rx("vcan0");
  for (int i = 0; i < 50; ++i) {
    ASSERT_TRUE(tx.send(frame(static_cast<canid_t>(i + 1), static_cast<std::uint8_t>(i % 9),
                              static_cast<std::uint8_t>(i))));
  }
  can_frame f;
  for (int i = 0; i < 50; ++i) {
    ASSERT_TRUE(rx.receive(f, 200000)) << i;
    expectSame(f, frame(static_cast<canid_t>(i + 1), static_cast<std::uint8_t>(i % 9),
                        static_cast<std::uint8_t>(i)));
  }
  EXPECT_FALSE(tx.receive(f, 0)) << "own frames are not received";
  rx.setFilters({{0x42, CAN_SFF_MASK}});
  tx.send(frame(0x41, 1, 0));
  tx.send(frame(0x42, 2, 7));
  ASSERT_TRUE(rx.receive(f, 200000));
  EXPECT_EQ(f.can_id, 0x42u);
  EXPECT_FALSE(rx.receive(f, 20000));
  EXPECT_EQ(rx.stats().rx_frames, 51u);
  EXPECT_EQ(rx.stats().rx_dropped, 0u);
  EXPECT_EQ(rx.stats().error_frames, 0u);
}

}  // namespace
}  // namespace rpc::can
