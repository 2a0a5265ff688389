#include "rpc/bus/lcm_wire.hpp"

#include <arpa/inet.h>

#include <cstring>

namespace rpc::bus::wire {

uint32_t read_u32(const uint8_t* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | uint32_t{p[3]};
}
uint16_t read_u16(const uint8_t* p) { return static_cast<uint16_t>((p[0] << 8) | p[1]); }
void write_u32(uint8_t* p, uint32_t v) {
  p[0] = static_cast<uint8_t>(v >> 24);
  p[1] = static_cast<uint8_t>(v >> 16);
  p[2] = static_cast<uint8_t>(v >> 8);
  p[3] = static_cast<uint8_t>(v);
}
void write_u16(uint8_t* p, uint16_t v) {
  p[0] = static_cast<uint8_t>(v >> 8);
  p[1] = static_cast<uint8_t>(v);
}

namespace {

// A NUL-terminated channel name of at most kMaxChannel characters starting at p (< end).
bool read_channel(const uint8_t* p, const uint8_t* end, std::string_view& out) {
  const uint8_t* nul = static_cast<const uint8_t*>(std::memchr(p, 0, static_cast<std::size_t>(end - p)));
  if (nul == nullptr || nul == p || nul - p > kMaxChannel) return false;
  out = std::string_view(reinterpret_cast<const char*>(p), static_cast<std::size_t>(nul - p));
  return true;
}

}  // namespace

Datagram parse(const uint8_t* buf, int len) {
  Datagram d;
  if (len < kShortHeader) return d;
  const uint8_t* end = buf + len;
  const uint32_t magic = read_u32(buf);
  d.seqno = read_u32(buf + 4);
  if (magic == kMagicShort) {
    if (!read_channel(buf + kShortHeader, end, d.channel)) return d;
    d.data = buf + kShortHeader + d.channel.size() + 1;
    d.size = static_cast<int>(end - d.data);
    d.kind = Kind::kShort;
    return d;
  }
  if (magic != kMagicFragment || len < kFragmentHeader) return d;
  d.payload_size = read_u32(buf + 8);
  d.fragment_offset = read_u32(buf + 12);
  d.fragment_no = read_u16(buf + 16);
  d.fragments = read_u16(buf + 18);
  const uint8_t* p = buf + kFragmentHeader;
  if (d.fragments == 0 || d.fragment_no >= d.fragments) return d;
  if (d.fragment_no == 0) {
    if (d.fragment_offset != 0 || !read_channel(p, end, d.channel)) return d;
    p += d.channel.size() + 1;
  }
  d.data = p;
  d.size = static_cast<int>(end - p);
  if (static_cast<uint64_t>(d.fragment_offset) + static_cast<uint64_t>(d.size) > d.payload_size) return d;
  d.kind = Kind::kFragment;
  return d;
}

FragmentAssembler::FragmentAssembler(int slots, uint32_t max_payload)
    : slots_(static_cast<std::size_t>(slots)), max_payload_(max_payload) {}

FragmentAssembler::Result FragmentAssembler::add(uint64_t sender, const Datagram& d, std::string_view& channel,
                                                 const uint8_t*& payload, int& size) {
  ++clock_;
  Slot* slot = nullptr;
  for (Slot& s : slots_) {
    if (s.used && s.sender == sender && s.seqno == d.seqno) slot = &s;
  }
  if (slot == nullptr) {
    if (d.fragment_no != 0) return Result::kRejected;  // LCM: a message starts with fragment 0
    if (d.payload_size > max_payload_) return Result::kTooLarge;
    // A new message from this sender replaces its older incomplete one; else the oldest slot.
    for (Slot& s : slots_) {
      if (s.used && s.sender == sender) slot = &s;
    }
    if (slot == nullptr) {
      for (Slot& s : slots_) {
        if (!s.used) {
          slot = &s;
          break;
        }
      }
    }
    if (slot == nullptr) {
      slot = &slots_.front();
      for (Slot& s : slots_) {
        if (s.last_use < slot->last_use) slot = &s;
      }
    }
    if (slot->used) ++evicted_;
    slot->used = true;
    slot->sender = sender;
    slot->seqno = d.seqno;
    slot->payload_size = d.payload_size;
    slot->fragments = d.fragments;
    slot->received = 0;
    slot->bytes = 0;
    std::memcpy(slot->channel, d.channel.data(), d.channel.size());
    slot->channel[d.channel.size()] = 0;
    if (slot->capacity < d.payload_size) {
      slot->buf.reset(new uint8_t[d.payload_size]);
      slot->capacity = d.payload_size;
    }
    if (slot->seen.size() < d.fragments) slot->seen.resize(d.fragments);
    std::memset(slot->seen.data(), 0, d.fragments);
  } else if (d.payload_size != slot->payload_size || d.fragments != slot->fragments) {
    slot->used = false;
    return Result::kRejected;
  }
  slot->last_use = clock_;
  if (slot->seen[d.fragment_no] != 0) return Result::kIncomplete;  // duplicate
  slot->seen[d.fragment_no] = 1;
  std::memcpy(slot->buf.get() + d.fragment_offset, d.data, static_cast<std::size_t>(d.size));
  ++slot->received;
  slot->bytes += static_cast<uint32_t>(d.size);
  if (slot->received < slot->fragments) return Result::kIncomplete;
  slot->used = false;
  if (slot->bytes != slot->payload_size) return Result::kRejected;
  channel = std::string_view(slot->channel);
  payload = slot->buf.get();
  size = static_cast<int>(slot->payload_size);
  return Result::kComplete;
}

std::vector<sock_filter> channel_filter(const std::vector<std::string>& channels, bool all, uint16_t own_port,
                                        const std::vector<uint32_t>& own_addrs) {
  constexpr uint32_t kUdpHeader = 8, kAccept = 0xffffffffu;
  constexpr uint32_t kChannelAt = kUdpHeader + kShortHeader;
  std::vector<sock_filter> p;
  auto stmt = [&p](uint16_t code, uint32_t k) { p.push_back(sock_filter{code, 0, 0, k}); };
  auto jump = [&p](uint16_t code, uint32_t k, uint8_t jt, uint8_t jf) { p.push_back(sock_filter{code, jt, jf, k}); };
  if (own_port != 0 && !own_addrs.empty() && own_addrs.size() < 200) {
    // [ldh port] [jeq own? : skip] [ld src addr] [jeq a_i -> drop]... [ja past drop] [ret 0]
    const auto k = static_cast<uint8_t>(own_addrs.size());
    stmt(BPF_LD | BPF_H | BPF_ABS, 0);  // UDP source port
    jump(BPF_JMP | BPF_JEQ | BPF_K, ntohs(own_port), 0, static_cast<uint8_t>(k + 3));
    stmt(BPF_LD | BPF_W | BPF_ABS, static_cast<uint32_t>(SKF_NET_OFF + 12));  // IPv4 source address
    for (uint8_t i = 0; i < k; ++i) jump(BPF_JMP | BPF_JEQ | BPF_K, ntohl(own_addrs[i]), static_cast<uint8_t>(k - i), 0);
    stmt(BPF_JMP | BPF_JA, 1);
    stmt(BPF_RET | BPF_K, 0);  // our own datagram
  }
  if (all) {
    stmt(BPF_RET | BPF_K, kAccept);
    return p;
  }
  // Not a whole small-message header, or not "LC02": accept (fragments, junk to be counted).
  stmt(BPF_LD | BPF_W | BPF_LEN, 0);
  jump(BPF_JMP | BPF_JGE | BPF_K, kChannelAt + 1, 1, 0);
  stmt(BPF_RET | BPF_K, kAccept);
  stmt(BPF_LD | BPF_W | BPF_ABS, kUdpHeader);
  jump(BPF_JMP | BPF_JEQ | BPF_K, kMagicShort, 1, 0);
  stmt(BPF_RET | BPF_K, kAccept);
  for (const std::string& ch : channels) {
    if (ch.empty() || ch.size() > static_cast<std::size_t>(kMaxChannel)) continue;
    std::string name = ch;
    name.push_back('\0');
    // Block: [len check] [loads and compares ...] [ret accept]; a failed check jumps past it.
    std::vector<sock_filter> block;
    block.push_back(sock_filter{BPF_LD | BPF_W | BPF_LEN, 0, 0, 0});
    block.push_back(sock_filter{BPF_JMP | BPF_JGE | BPF_K, 0, 0, kChannelAt + static_cast<uint32_t>(name.size())});
    std::vector<std::size_t> fail_jumps{block.size() - 1};
    std::size_t i = 0;
    while (i < name.size()) {
      const std::size_t left = name.size() - i;
      const std::size_t n = left >= 4 ? 4 : left >= 2 ? 2 : 1;
      uint32_t v = 0;
      for (std::size_t b = 0; b < n; ++b) v = (v << 8) | static_cast<uint8_t>(name[i + b]);
      const uint16_t size = n == 4 ? BPF_W : n == 2 ? BPF_H : BPF_B;
      block.push_back(sock_filter{static_cast<uint16_t>(BPF_LD | size | BPF_ABS), 0, 0, kChannelAt + static_cast<uint32_t>(i)});
      block.push_back(sock_filter{BPF_JMP | BPF_JEQ | BPF_K, 0, 0, v});
      fail_jumps.push_back(block.size() - 1);
      i += n;
    }
    block.push_back(sock_filter{BPF_RET | BPF_K, 0, 0, kAccept});
    // Jump offsets are relative to the next instruction: the failure target is the block's end.
    for (std::size_t j : fail_jumps) block[j].jf = static_cast<uint8_t>(block.size() - (j + 1));
    p.insert(p.end(), block.begin(), block.end());
  }
  stmt(BPF_RET | BPF_K, 0);  // a small message on a channel nobody here reads
  return p;
}

}  // namespace rpc::bus::wire
