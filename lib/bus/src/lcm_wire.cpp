#include "rpc/bus/lcm_wire.hpp"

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

}  // namespace rpc::bus::wire
