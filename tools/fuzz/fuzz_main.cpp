// rpc_fuzz: a hostile publisher on an LCM group, for the fault campaign (docs/reliability.md).
//   rpc_fuzz --lcm URL [--channels all|A,B,..] [--record S] [--rate N] [--count N | --duration S]
//            [--seed N] [--only junk] [--zero CH:type,CH:type,...]
// Records the group's real traffic for --record seconds (default 1), then sends --count mutated
// datagrams (rpc::fuzz::Mutator: replays, truncations, flipped bytes, bad counts, NaN/Inf,
// wrong fingerprints, random bodies, bad headers, garbage fragments, non-LCM junk) at --rate
// datagrams per second from a socket of its own, and prints what it sent per class.
// --only junk: no copies of real messages, only bad headers, garbage fragments and non-LCM
// bytes (a flood). --zero adds, for channels nobody publishes during the recording (OPERATOR,
// GAINS, ...), the smallest valid message of the named type as the sample to mutate.
// Exit 0 when everything was sent.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <ctime>
#include <set>
#include <sstream>
#include <string>

#include "mutator.hpp"
#include "rpc/bus/lcm_bus.hpp"
#include "rpc/runtime/clock.hpp"
#include "rpc/runtime/process_args.hpp"
#include "rpc/runtime/shutdown.hpp"

namespace {

struct Group {
  sockaddr_in addr{};
  int ttl = 0;
};

// udpm://A.B.C.D:PORT?ttl=N
bool parse_group(const std::string& url, Group& g) {
  const std::string p = "udpm://";
  if (url.rfind(p, 0) != 0) return false;
  const std::string rest = url.substr(p.size());
  const auto colon = rest.find(':'), q = rest.find('?');
  if (colon == std::string::npos) return false;
  g.addr.sin_family = AF_INET;
  if (inet_pton(AF_INET, rest.substr(0, colon).c_str(), &g.addr.sin_addr) != 1) return false;
  g.addr.sin_port = htons(static_cast<uint16_t>(std::stoi(rest.substr(colon + 1, q - colon - 1))));
  const auto t = rest.find("ttl=");
  g.ttl = t == std::string::npos ? 0 : std::stoi(rest.substr(t + 4));
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const auto args = rpc::runtime::parse_process_args(argc, argv, "rpc_fuzz");
    rpc::runtime::install_shutdown_handlers();
    const std::string url = rpc::bus::resolve_lcm_url(args.lcm_url);
    Group g;
    if (!parse_group(url, g)) {
      std::fprintf(stderr, "rpc_fuzz: needs a udpm:// URL, got '%s'\n", url.c_str());
      return 2;
    }
    const double rate = std::stod(args.get("rate", "10000"));
    const double duration = std::stod(args.get("duration", "0"));
    const long long count = duration > 0 ? static_cast<long long>(rate * duration) : std::stoll(args.get("count", "100000"));
    const bool junk_only = args.get("only") == "junk";
    std::set<std::string> wanted;
    {
      std::stringstream ss(args.get("channels", "all"));
      for (std::string c; std::getline(ss, c, ',');) wanted.insert(c);
    }
    const bool all = wanted.count("all") > 0;
    std::vector<std::pair<std::string, std::vector<uint8_t>>> zeros;
    {
      std::stringstream ss(args.get("zero", ""));
      for (std::string item; std::getline(ss, item, ',');) {
        const auto colon = item.find(':');
        const auto enc = colon == std::string::npos ? std::vector<uint8_t>{} : rpc::fuzz::zero_encoding(item.substr(colon + 1));
        if (enc.empty()) {
          std::fprintf(stderr, "rpc_fuzz: --zero %s: expected CHANNEL:type of lcmtypes/\n", item.c_str());
          return 2;
        }
        zeros.emplace_back(item.substr(0, colon), enc);
      }
    }

    rpc::fuzz::Mutator mut(std::stoull(args.get("seed", "1")));
    if (!junk_only) {
      rpc::bus::LcmBus bus(url);
      bus.subscribe_raw("", [&](const rpc::bus::RawMessage& m) {
        const std::string ch(m.channel);
        if (all || wanted.count(ch)) mut.add(ch, m.data, m.size);
      });
      const int64_t end = rpc::runtime::mono_us() + static_cast<int64_t>(std::stod(args.get("record", "1")) * 1e6);
      while (rpc::runtime::mono_us() < end && !rpc::runtime::shutdown_requested()) bus.handle(10000);
      for (const auto& [ch, enc] : zeros) mut.add(ch, enc.data(), static_cast<int>(enc.size()));
      std::printf("rpc_fuzz: recorded %zu channels\n", mut.channels());
    }

    const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    const unsigned char ttl = static_cast<unsigned char>(g.ttl), loop = 1;
    ::setsockopt(fd, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof(ttl));
    ::setsockopt(fd, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof(loop));
    std::array<long long, static_cast<std::size_t>(rpc::fuzz::Kind::kNum)> sent{};
    std::vector<uint8_t> d;
    const int64_t t0 = rpc::runtime::mono_us();
    long long n = 0;
    while (n < count && !rpc::runtime::shutdown_requested()) {
      // Pace: by now (t - t0) * rate datagrams should be out; send them, then sleep 1 ms.
      const auto due = static_cast<long long>(static_cast<double>(rpc::runtime::mono_us() - t0) * 1e-6 * rate) + 1;
      for (; n < count && n < due; ++n) {
        rpc::fuzz::Kind k = mut.next(d);
        if (junk_only && k < rpc::fuzz::Kind::kBadHeader) {
          --n;
          continue;
        }
        ::sendto(fd, d.data(), d.size(), 0, reinterpret_cast<const sockaddr*>(&g.addr), sizeof(g.addr));
        ++sent[static_cast<std::size_t>(k)];
      }
      const timespec ts{0, 1000000};
      ::nanosleep(&ts, nullptr);
    }
    ::close(fd);
    const double wall = static_cast<double>(rpc::runtime::mono_us() - t0) * 1e-6;
    std::printf("rpc_fuzz: sent %lld datagrams in %.1f s (%.0f/s):", n, wall, static_cast<double>(n) / wall);
    for (std::size_t k = 0; k < sent.size(); ++k) {
      if (sent[k] > 0) std::printf(" %s %lld", rpc::fuzz::to_string(static_cast<rpc::fuzz::Kind>(k)), sent[k]);
    }
    std::printf("\n");
    return n == count ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rpc_fuzz: %s\n", e.what());
    return 2;
  }
}
