#include "rpc/bus/lcm_bus.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <ifaddrs.h>
#include <lcm/lcm.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <stdexcept>
#include <vector>

#include "rpc/bus/lcm_wire.hpp"

namespace rpc::bus {
namespace {

constexpr const char* kDefaultUrl = "udpm://239.255.76.67:7667?ttl=0";

int64_t mono_us() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000 + ts.tv_nsec / 1000;
}

// Waits until `fd` is readable or timeout_us passed (< 0: forever). True when readable.
bool wait_readable(int fd, int64_t timeout_us) {
  pollfd p{fd, POLLIN, 0};
  timespec ts{};
  timespec* tsp = nullptr;
  if (timeout_us >= 0) {
    ts.tv_sec = static_cast<time_t>(timeout_us / 1000000);
    ts.tv_nsec = static_cast<long>((timeout_us % 1000000) * 1000);
    tsp = &ts;
  }
  const int r = ::ppoll(&p, 1, tsp, nullptr);
  return r > 0 && (p.revents & POLLIN) != 0;
}

struct UdpmParams {
  in_addr group{};
  uint16_t port = 0;
  int ttl = 0;
  int recv_buf = 4 << 20;
};

[[noreturn]] void bad_url(const std::string& url, const std::string& what) {
  throw std::runtime_error("LCM URL '" + url + "': " + what);
}

UdpmParams parse_udpm(const std::string& url) {
  UdpmParams p;
  std::string rest = url.substr(std::strlen("udpm://"));
  std::string query;
  const auto q = rest.find('?');
  if (q != std::string::npos) {
    query = rest.substr(q + 1);
    rest = rest.substr(0, q);
  }
  const auto colon = rest.find(':');
  const std::string host = colon == std::string::npos ? rest : rest.substr(0, colon);
  const std::string port = colon == std::string::npos ? "7667" : rest.substr(colon + 1);
  if (inet_pton(AF_INET, host.empty() ? "239.255.76.67" : host.c_str(), &p.group) != 1) {
    bad_url(url, "'" + host + "' is not an IPv4 address");
  }
  if ((ntohl(p.group.s_addr) >> 28) != 0xE) bad_url(url, "'" + host + "' is not a multicast address");
  char* end = nullptr;
  const long port_n = std::strtol(port.c_str(), &end, 10);
  if (*end != 0 || port_n <= 0 || port_n > 65535) bad_url(url, "bad port '" + port + "'");
  p.port = static_cast<uint16_t>(port_n);
  std::size_t i = 0;
  while (i < query.size()) {
    auto amp = query.find('&', i);
    if (amp == std::string::npos) amp = query.size();
    const std::string kv = query.substr(i, amp - i);
    i = amp + 1;
    const auto eq = kv.find('=');
    if (eq == std::string::npos) bad_url(url, "option '" + kv + "' has no value");
    const std::string k = kv.substr(0, eq), v = kv.substr(eq + 1);
    const long n = std::strtol(v.c_str(), &end, 10);
    if (*end != 0) bad_url(url, "option " + k + ": '" + v + "' is not a number");
    if (k == "ttl") {
      if (n < 0 || n > 255) bad_url(url, "ttl must be 0..255");
      p.ttl = static_cast<int>(n);
    } else if (k == "recv_buf_size") {
      if (n <= 0) bad_url(url, "recv_buf_size must be > 0");
      p.recv_buf = static_cast<int>(n);
    } else if (k != "transmit_only") {
      bad_url(url, "unknown option '" + k + "' (ttl, recv_buf_size)");
    }
  }
  return p;
}

}  // namespace

namespace {
bool env_is(const char* name, const char* value) {
  const char* v = std::getenv(name);
  return v != nullptr && std::strcmp(v, value) == 0;
}
}  // namespace

std::string resolve_lcm_url(const std::string& url) {
  if (!url.empty()) return url;
  const char* env = std::getenv("LCM_DEFAULT_URL");
  return env != nullptr && env[0] != '\0' ? std::string(env) : std::string(kDefaultUrl);
}

// ---------------------------------------------------------------------------------------------
class LcmBus::Transport {
 public:
  explicit Transport(LcmBus& bus) : bus_(bus) {}
  virtual ~Transport() = default;
  virtual bool publish(std::string_view channel, const uint8_t* data, int size) = 0;
  virtual int handle(int64_t timeout_us) = 0;
  virtual int fileno() const = 0;
  virtual int receive_buffer() const { return 0; }
  /// Lets only these channels' small messages through (all = no filter). Returns the number of
  /// channels filtered on, -1 when there is no filter.
  virtual int set_channels(bool /*all*/, const std::vector<std::string>& /*channels*/) { return -1; }

 protected:
  void deliver(const RawMessage& m) { bus_.dispatch(m); }
  bool wanted(std::string_view ch) const { return bus_.wanted(ch); }
  void reject(Reject r) { bus_.stats().count(bus_.stats().transport(), r); }
  LcmBus& bus_;
};

namespace {

class UdpmTransport final : public LcmBus::Transport {
 public:
  UdpmTransport(LcmBus& bus, const std::string& url, const LcmBusOptions& o)
      : Transport(bus),
        deliver_own_(o.deliver_own),
        kernel_filter_(o.kernel_filter && !env_is("RPC_LCM_KERNEL_FILTER", "0")),
        frags_(o.fragment_slots, o.max_message_bytes) {
    const UdpmParams p = parse_udpm(url);
    // Transmit socket: bound to an ephemeral port we know (to recognise our own datagrams).
    tx_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    if (tx_ < 0) fail(url, "socket");
    sockaddr_in any{};
    any.sin_family = AF_INET;
    any.sin_addr.s_addr = htonl(INADDR_ANY);
    if (::bind(tx_, reinterpret_cast<sockaddr*>(&any), sizeof(any)) != 0) fail(url, "bind (transmit)");
    sockaddr_in self{};
    socklen_t len = sizeof(self);
    ::getsockname(tx_, reinterpret_cast<sockaddr*>(&self), &len);
    own_port_ = self.sin_port;
    const unsigned char ttl = static_cast<unsigned char>(p.ttl), loop = 1;
    ::setsockopt(tx_, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof(ttl));
    ::setsockopt(tx_, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof(loop));
    dest_.sin_family = AF_INET;
    dest_.sin_addr = p.group;
    dest_.sin_port = htons(p.port);
    // Receive socket: shared port (SO_REUSEADDR, as liblcm does), group joined, buffer sized.
    rx_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
    if (rx_ < 0) fail(url, "socket");
    const int one = 1;
    ::setsockopt(rx_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
    sockaddr_in bind_addr{};
    bind_addr.sin_family = AF_INET;
    bind_addr.sin_addr.s_addr = htonl(INADDR_ANY);
    bind_addr.sin_port = htons(p.port);
    if (::bind(rx_, reinterpret_cast<sockaddr*>(&bind_addr), sizeof(bind_addr)) != 0) fail(url, "bind");
    ip_mreq mreq{};
    mreq.imr_multiaddr = p.group;
    mreq.imr_interface.s_addr = htonl(INADDR_ANY);
    if (::setsockopt(rx_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &mreq, sizeof(mreq)) != 0) {
      fail(url, "joining the multicast group (is there a multicast route? ip route add 224.0.0.0/4 dev lo)");
    }
    if (::setsockopt(rx_, SOL_SOCKET, SO_RCVBUFFORCE, &p.recv_buf, sizeof(p.recv_buf)) != 0) {
      ::setsockopt(rx_, SOL_SOCKET, SO_RCVBUF, &p.recv_buf, sizeof(p.recv_buf));
    }
    len = sizeof(rcvbuf_);
    ::getsockopt(rx_, SOL_SOCKET, SO_RCVBUF, &rcvbuf_, &len);
    collect_own_addresses();
    bufs_.resize(static_cast<std::size_t>(kBatch) * kSlot);
    for (int i = 0; i < kBatch; ++i) {
      iov_[i].iov_base = bufs_.data() + static_cast<std::size_t>(i) * kSlot;
      iov_[i].iov_len = kSlot;
      msgs_[i].msg_hdr.msg_iov = &iov_[i];
      msgs_[i].msg_hdr.msg_iovlen = 1;
      msgs_[i].msg_hdr.msg_name = &from_[i];
      msgs_[i].msg_hdr.msg_namelen = sizeof(from_[i]);
    }
  }
  ~UdpmTransport() override {
    if (rx_ >= 0) ::close(rx_);
    if (tx_ >= 0) ::close(tx_);
  }

  bool publish(std::string_view channel, const uint8_t* data, int size) override {
    if (channel.empty() || channel.size() > static_cast<std::size_t>(wire::kMaxChannel) || size < 0) return false;
    const uint32_t seq = seqno_++;
    const int ch = static_cast<int>(channel.size()) + 1;
    uint8_t hdr[wire::kFragmentHeader];
    if (wire::kShortHeader + ch + size <= wire::kMaxDatagram) {
      wire::write_u32(hdr, wire::kMagicShort);
      wire::write_u32(hdr + 4, seq);
      return send(hdr, wire::kShortHeader, channel, data, size);
    }
    const int first = wire::kMaxDatagram - wire::kFragmentHeader - ch;
    const int rest = wire::kMaxDatagram - wire::kFragmentHeader;
    const int n = 1 + (size - first + rest - 1) / rest;
    if (n > 65535) return false;
    int offset = 0;
    for (int i = 0; i < n; ++i) {
      const int len = std::min(i == 0 ? first : rest, size - offset);
      wire::write_u32(hdr, wire::kMagicFragment);
      wire::write_u32(hdr + 4, seq);
      wire::write_u32(hdr + 8, static_cast<uint32_t>(size));
      wire::write_u32(hdr + 12, static_cast<uint32_t>(offset));
      wire::write_u16(hdr + 16, static_cast<uint16_t>(i));
      wire::write_u16(hdr + 18, static_cast<uint16_t>(n));
      if (!send(hdr, wire::kFragmentHeader, i == 0 ? channel : std::string_view(), data + offset, len)) {
        return false;
      }
      offset += len;
    }
    return true;
  }

  int handle(int64_t timeout_us) override {
    if (timeout_us != 0 && !wait_readable(rx_, timeout_us)) return 0;
    int handled = 0;
    for (int rounds = 0; rounds < kMaxRoundsPerHandle; ++rounds) {
      for (int i = 0; i < kBatch; ++i) msgs_[i].msg_hdr.msg_namelen = sizeof(from_[i]);
      const int n = ::recvmmsg(rx_, msgs_, kBatch, MSG_DONTWAIT, nullptr);
      if (n <= 0) break;
      const int64_t now = mono_us();
      for (int i = 0; i < n; ++i) {
        handled += on_datagram(static_cast<const uint8_t*>(iov_[i].iov_base), static_cast<int>(msgs_[i].msg_len),
                               from_[i], now);
      }
      if (n < kBatch) break;
    }
    return handled;
  }

  int fileno() const override { return rx_; }
  int receive_buffer() const override { return rcvbuf_; }

  int set_channels(bool all, const std::vector<std::string>& channels) override {
    if (!kernel_filter_ || (all && deliver_own_)) {
      const int unused = 0;  // (the kernel wants an int-sized option even here)
      if (filtered_) ::setsockopt(rx_, SOL_SOCKET, SO_DETACH_FILTER, &unused, sizeof(unused));
      filtered_ = false;
      return -1;
    }
    std::vector<sock_filter> prog = deliver_own_ ? wire::channel_filter(channels, all)
                                                 : wire::channel_filter(channels, all, own_port_, own_addrs_);
    sock_fprog f{static_cast<unsigned short>(prog.size()), prog.data()};
    if (::setsockopt(rx_, SOL_SOCKET, SO_ATTACH_FILTER, &f, sizeof(f)) != 0) {
      filtered_ = false;  // (the kernel refused: every datagram keeps arriving, as without a filter)
      return -1;
    }
    filtered_ = true;
    return all ? -1 : static_cast<int>(channels.size());
  }

 private:
  static constexpr int kBatch = 16;
  static constexpr int kSlot = 65536;
  static constexpr int kMaxRoundsPerHandle = 64;  // then return, so the caller's timers run
  static constexpr char kNul[1] = {0};

  [[noreturn]] static void fail(const std::string& url, const char* what) {
    throw std::runtime_error("LCM URL '" + url + "': " + what + ": " + std::strerror(errno));
  }

  // One datagram: header, channel and its NUL (when not empty), data.
  bool send(uint8_t* hdr, int hdr_len, std::string_view channel, const uint8_t* data, int len) {
    iovec v[4] = {{hdr, static_cast<std::size_t>(hdr_len)},
                  {const_cast<char*>(channel.data()), channel.size()},
                  {const_cast<char*>(kNul), channel.empty() ? 0u : 1u},
                  {const_cast<uint8_t*>(data), static_cast<std::size_t>(len)}};
    msghdr m{};
    m.msg_name = &dest_;
    m.msg_namelen = sizeof(dest_);
    m.msg_iov = v;
    m.msg_iovlen = 4;
    return ::sendmsg(tx_, &m, 0) >= 0;
  }

  // Our datagrams leave from one of this host's addresses, or from 0.0.0.0 (a namespace whose only
  // interface is lo, multicast routed to it without a source address).
  void collect_own_addresses() {
    own_addrs_.push_back(htonl(INADDR_ANY));
    ifaddrs* list = nullptr;
    if (::getifaddrs(&list) != 0) return;
    for (ifaddrs* a = list; a != nullptr; a = a->ifa_next) {
      if (a->ifa_addr != nullptr && a->ifa_addr->sa_family == AF_INET) {
        own_addrs_.push_back(reinterpret_cast<sockaddr_in*>(a->ifa_addr)->sin_addr.s_addr);
      }
    }
    ::freeifaddrs(list);
  }

  bool is_own(const sockaddr_in& from) const {
    if (from.sin_port != own_port_) return false;
    for (uint32_t a : own_addrs_) {
      if (a == from.sin_addr.s_addr) return true;
    }
    return false;
  }

  int on_datagram(const uint8_t* buf, int len, const sockaddr_in& from, int64_t now) {
    const wire::Datagram d = wire::parse(buf, len);
    if (d.kind == wire::Kind::kInvalid) {
      reject(Reject::kNotLcm);
      return 0;
    }
    if (!deliver_own_ && is_own(from)) return 0;
    const uint64_t sender = (uint64_t{from.sin_addr.s_addr} << 16) | from.sin_port;
    if (d.kind == wire::Kind::kShort) {
      if (!wanted(d.channel)) return 0;
      deliver(RawMessage{d.channel, d.data, d.size, now, sender});
      return 1;
    }
    if (d.fragment_no == 0 && !wanted(d.channel)) return 0;
    std::string_view ch;
    const uint8_t* payload = nullptr;
    int size = 0;
    const auto evicted = frags_.evicted();
    const auto r = frags_.add(sender, d, ch, payload, size);
    if (frags_.evicted() != evicted) reject(Reject::kBadFragment);
    if (r == wire::FragmentAssembler::Result::kRejected) {
      // A continuation of a message we never started (unwanted channel, or lost fragment 0)
      // is expected traffic; an inconsistent header is not.
      if (d.fragment_no == 0) reject(Reject::kBadFragment);
      return 0;
    }
    if (r == wire::FragmentAssembler::Result::kTooLarge) {
      reject(Reject::kTooLarge);
      return 0;
    }
    if (r != wire::FragmentAssembler::Result::kComplete) return 0;
    deliver(RawMessage{ch, payload, size, now, sender});
    return 1;
  }

  int rx_ = -1, tx_ = -1;
  sockaddr_in dest_{};
  uint16_t own_port_ = 0;
  std::vector<uint32_t> own_addrs_;
  uint32_t seqno_ = 0;
  int rcvbuf_ = 0;
  bool deliver_own_;
  bool kernel_filter_;
  bool filtered_ = false;
  wire::FragmentAssembler frags_;
  std::vector<uint8_t> bufs_;
  mmsghdr msgs_[kBatch]{};
  iovec iov_[kBatch]{};
  sockaddr_in from_[kBatch]{};
};

// Any other provider: liblcm, with one raw subscription to every channel.
class LiblcmTransport final : public LcmBus::Transport {
 public:
  LiblcmTransport(LcmBus& bus, const std::string& url) : Transport(bus) {
    lcm_ = lcm_create(url.c_str());
    if (lcm_ == nullptr) throw std::runtime_error("LCM URL '" + url + "': liblcm cannot start it");
    lcm_subscribe(lcm_, ".*", &LiblcmTransport::on_message, this);
  }
  ~LiblcmTransport() override { lcm_destroy(lcm_); }

  bool publish(std::string_view channel, const uint8_t* data, int size) override {
    char name[wire::kMaxChannel + 1];
    if (channel.empty() || channel.size() > static_cast<std::size_t>(wire::kMaxChannel)) return false;
    std::memcpy(name, channel.data(), channel.size());
    name[channel.size()] = 0;
    return lcm_publish(lcm_, name, data, static_cast<unsigned>(size)) == 0;
  }
  int handle(int64_t timeout_us) override {
    int handled = 0;
    int wait_ms = timeout_us < 0 ? -1 : static_cast<int>((timeout_us + 999) / 1000);
    for (;;) {
      const int r = wait_ms < 0 ? lcm_handle(lcm_) == 0 : lcm_handle_timeout(lcm_, wait_ms);
      if (r <= 0) break;
      handled += r;
      wait_ms = 0;
    }
    return handled;
  }
  int fileno() const override { return lcm_get_fileno(lcm_); }

 private:
  static void on_message(const lcm_recv_buf_t* rbuf, const char* channel, void* user) {
    auto* self = static_cast<LiblcmTransport*>(user);
    const std::string_view ch(channel);
    if (!self->wanted(ch)) return;
    self->deliver(RawMessage{ch, static_cast<const uint8_t*>(rbuf->data), static_cast<int>(rbuf->data_size), mono_us()});
  }
  lcm_t* lcm_ = nullptr;
};

}  // namespace

LcmBus::LcmBus(const std::string& url, LcmBusOptions options) : url_(resolve_lcm_url(url)) {
  if (url_.rfind("udpm://", 0) == 0) {
    t_ = std::make_unique<UdpmTransport>(*this, url_, options);
  } else {
    t_ = std::make_unique<LiblcmTransport>(*this, url_);
  }
  subscriptions_changed();  // no subscription yet: nothing but what must be counted gets through
}

LcmBus::~LcmBus() = default;

bool LcmBus::publish_raw(std::string_view channel, const uint8_t* data, int size) {
  if (t_->publish(channel, data, size)) return true;
  ++publish_errors_;
  return false;
}

int LcmBus::handle(int64_t timeout_us) { return t_->handle(timeout_us); }
int LcmBus::fileno() const { return t_->fileno(); }
int LcmBus::receive_buffer_bytes() const { return t_->receive_buffer(); }
int LcmBus::kernel_filter_channels() const { return filter_channels_; }

void LcmBus::subscriptions_changed() {
  bool all = false;
  const std::vector<std::string> channels = subscribed_channels(&all);
  filter_channels_ = t_->set_channels(all, channels);
}

}  // namespace rpc::bus
