// LCM ping-pong between two processes over real udpm: a JOINT_COMMAND-sized
// message (27 joints) sent at 1 kHz for 10 s (configurable), echoed by a second
// process; prints round-trip latency p50/p99/max, lost messages, and the
// encode/decode cost per message.
//   bench_lcm_pingpong [seconds] [url]
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "../../tests/runtime/test_helpers.hpp"
#include "rpc/joint_command_t.hpp"
#include "rpc/runtime/clock.hpp"
#include "../../tests/common/lcm_test_node.hpp"
#include "rpc/runtime/rate_loop.hpp"

namespace {
using namespace rpc::runtime;
using rpc::test::LcmNode;
using rpc::test::RxInfo;

rpc::joint_command_t make_command() {
  rpc::joint_command_t c{};
  c.num_joints = 27;
  for (auto* f : {&c.q_des, &c.qd_des, &c.kp, &c.kd, &c.tau_ff}) f->assign(27, 0.123);
  c.mode = 0;
  return c;
}

int pong(const std::string& url, double seconds) {
  LcmNode node(url);
  node.subscribe<rpc::joint_command_t>("PING", [&](const rpc::joint_command_t& m, const RxInfo&) {
    node.publish("PONG", m);
  });
  const int64_t end = mono_us() + static_cast<int64_t>((seconds + 3.0) * 1e6);
  while (mono_us() < end) {
    node.handle_timeout(50);
  }
  return 0;
}

double pct(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

void codec_cost() {
  const rpc::joint_command_t c = make_command();
  std::vector<uint8_t> buf(static_cast<std::size_t>(c.getEncodedSize()));
  const int n = 200000;
  int64_t t0 = mono_ns();
  for (int i = 0; i < n; ++i) c.encode(buf.data(), 0, static_cast<int>(buf.size()));
  const double enc = static_cast<double>(mono_ns() - t0) / n;
  rpc::joint_command_t d{};
  t0 = mono_ns();
  for (int i = 0; i < n; ++i) d.decode(buf.data(), 0, static_cast<int>(buf.size()));
  const double dec = static_cast<double>(mono_ns() - t0) / n;
  std::printf("| encode joint_command_t (27 joints, %zu bytes) | %.0f ns |\n", buf.size(), enc);
  std::printf("| decode joint_command_t | %.0f ns |\n", dec);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]) == "--pong") return pong(argv[2], std::atof(argv[3]));
  const double seconds = argc >= 2 ? std::atof(argv[1]) : 10.0;
  const std::string url = argc >= 3 ? argv[2] : rpc::test::unique_udpm_url(99);
  char self[4096] = {0};
  if (readlink("/proc/self/exe", self, sizeof(self) - 1) <= 0) return 1;
  const pid_t child = rpc::test::spawn({self, "--pong", url, std::to_string(seconds)});
  LcmNode node(url);
  const int total = static_cast<int>(seconds * 1000.0);
  std::vector<int64_t> sent(static_cast<std::size_t>(total) + 1, 0);
  std::vector<double> rtt_us;
  rtt_us.reserve(static_cast<std::size_t>(total));
  node.subscribe<rpc::joint_command_t>("PONG", [&](const rpc::joint_command_t& m, const RxInfo& rx) {
    // The bus's receive time (CLOCK_MONOTONIC as the datagram is read) against the send time.
    if (m.seq >= 1 && m.seq <= total) rtt_us.push_back(static_cast<double>(rx.recv_mono_us - sent[m.seq]));
  });
  usleep(500000);  // let the echo process join the group
  rpc::joint_command_t cmd = make_command();
  RateLoop loop(0.001);
  loop.start();
  for (int k = 1; k <= total; ++k) {
    cmd.seq = k;
    sent[static_cast<std::size_t>(k)] = mono_us();
    cmd.utime = sent[static_cast<std::size_t>(k)];
    node.publish("PING", cmd);
    node.handle_pending(0);
    loop.wait();
  }
  const int64_t drain = mono_us() + 500000;
  while (mono_us() < drain) node.handle_timeout(10);
  rpc::test::kill_and_reap(child);
  std::printf("| metric | value |\n|---|---|\n");
  std::printf("| messages sent at 1 kHz | %d (%.0f s) |\n", total, seconds);
  std::printf("| echoes received | %zu |\n", rtt_us.size());
  std::printf("| lost (either way) | %d |\n", total - static_cast<int>(rtt_us.size()));
  std::printf("| round trip p50 | %.1f us |\n", pct(rtt_us, 0.5));
  std::printf("| round trip p99 | %.1f us |\n", pct(rtt_us, 0.99));
  std::printf("| round trip max | %.1f us |\n", rtt_us.empty() ? 0.0 : *std::max_element(rtt_us.begin(), rtt_us.end()));
  std::printf("| sender deadline misses | %lld |\n", static_cast<long long>(loop.misses()));
  codec_cost();
  return 0;
}
