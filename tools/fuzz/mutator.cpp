#include "mutator.hpp"

#include <cmath>
#include <cstring>
#include <limits>

#include "rpc/bus/lcm_wire.hpp"
#include "rpc/schema/schema.hpp"

namespace rpc::fuzz {
namespace {

using rpc::schema::Struct;
using rpc::schema::Type;

int64_t read_be(const uint8_t* p, int n) {
  uint64_t v = 0;
  for (int i = 0; i < n; ++i) v = (v << 8) | p[i];
  if (n < 8 && (v >> (8 * n - 1)) != 0) v |= ~uint64_t{0} << (8 * n);  // sign-extend
  return static_cast<int64_t>(v);
}

bool is_integer(Type t) { return t == Type::kInt8 || t == Type::kInt16 || t == Type::kInt32 || t == Type::kInt64; }

// Walks one encoded struct (no fingerprint) from `pos`, collecting its count members' offsets.
bool walk(const Struct& s, const uint8_t* d, int size, int& pos, int depth, std::vector<std::pair<int, int>>& out) {
  if (depth > rpc::schema::kMaxDepth || s.members.size() > static_cast<std::size_t>(rpc::schema::kMaxMembers)) {
    return false;
  }
  int64_t value[rpc::schema::kMaxMembers] = {};
  bool counts[rpc::schema::kMaxMembers] = {};
  for (const auto& m : s.members) {
    for (const auto& dim : m.dims) {
      if (dim.variable) counts[dim.member] = true;
    }
  }
  for (std::size_t i = 0; i < s.members.size(); ++i) {
    const auto& m = s.members[i];
    int64_t n = 1;
    for (const auto& dim : m.dims) {
      const int64_t k = dim.variable ? value[dim.member] : dim.size;
      if (k < 0 || k > (1 << 20)) return false;
      n *= k;
    }
    const int fs = rpc::schema::fixed_size(m.type);
    if (m.dims.empty() && is_integer(m.type)) {
      if (pos + fs > size) return false;
      value[i] = read_be(d + pos, fs);
      if (counts[i]) out.emplace_back(pos, fs);
      pos += fs;
      continue;
    }
    for (int64_t e = 0; e < n; ++e) {
      if (m.type == Type::kString) {
        if (pos + 4 > size) return false;
        const int64_t len = read_be(d + pos, 4);
        if (len < 1 || pos + 4 + len > size) return false;
        pos += 4 + static_cast<int>(len);
      } else if (m.type == Type::kStruct) {
        if (m.nested == nullptr || !walk(*m.nested, d, size, pos, depth + 1, out)) return false;
      } else {
        if (pos + fs * (n - e) > size) return false;
        pos += static_cast<int>(fs * (n - e));
        break;
      }
    }
  }
  return true;
}

void zero_fields(const Struct& s, std::vector<uint8_t>& out, int depth) {
  if (depth > rpc::schema::kMaxDepth) return;
  for (const auto& m : s.members) {
    int64_t n = 1;
    bool variable = false;
    for (const auto& dim : m.dims) {
      variable = variable || dim.variable;
      n *= dim.variable ? 0 : dim.size;
    }
    if (variable) n = 0;
    for (int64_t e = 0; e < n; ++e) {
      if (m.type == Type::kString) {
        out.insert(out.end(), {0, 0, 0, 1, 0});
      } else if (m.type == Type::kStruct) {
        if (m.nested != nullptr) zero_fields(*m.nested, out, depth + 1);
      } else {
        out.insert(out.end(), static_cast<std::size_t>(rpc::schema::fixed_size(m.type)), 0);
      }
    }
  }
}

}  // namespace

std::vector<uint8_t> zero_encoding(const std::string& type) {
  std::vector<uint8_t> out;
  const Struct* s = rpc::schema::Registry::builtin().find(type);
  if (s == nullptr) return out;
  for (int b = 7; b >= 0; --b) out.push_back(static_cast<uint8_t>(static_cast<uint64_t>(s->fingerprint) >> (8 * b)));
  zero_fields(*s, out, 0);
  return out;
}

const char* to_string(Kind k) {
  static const char* const names[] = {"replay", "truncate", "flip", "count", "non-finite",
                                      "fingerprint", "random-body", "bad-header", "fragment", "not-lcm"};
  return k < Kind::kNum ? names[static_cast<int>(k)] : "?";
}

std::vector<std::pair<int, int>> count_fields(const uint8_t* data, int size) {
  std::vector<std::pair<int, int>> out;
  const Struct* s = rpc::schema::Registry::builtin().by_fingerprint(rpc::schema::read_fingerprint(data, size));
  if (s == nullptr) return out;
  int pos = 8;
  if (!walk(*s, data, size, pos, 0, out)) out.clear();
  return out;
}

Mutator::Mutator(uint64_t seed) : rng_(seed) {}

void Mutator::add(const std::string& channel, const uint8_t* data, int size, std::size_t per_channel) {
  for (auto& list : by_channel_) {
    if (list.front().channel != channel) continue;
    if (list.size() >= per_channel) list.erase(list.begin());
    list.push_back(Sample{channel, std::vector<uint8_t>(data, data + size)});
    return;
  }
  by_channel_.push_back({Sample{channel, std::vector<uint8_t>(data, data + size)}});
}

const Sample& Mutator::pick() {
  const auto& list = by_channel_[rng_() % by_channel_.size()];
  return list[rng_() % list.size()];
}

void Mutator::wrap(const std::string& channel, const std::vector<uint8_t>& payload, std::vector<uint8_t>& out) {
  out.resize(8);
  rpc::bus::wire::write_u32(out.data(), rpc::bus::wire::kMagicShort);
  rpc::bus::wire::write_u32(out.data() + 4, seq_++);
  out.insert(out.end(), channel.begin(), channel.end());
  out.push_back(0);
  out.insert(out.end(), payload.begin(), payload.end());
}

Kind Mutator::next(std::vector<uint8_t>& out) {
  auto random_bytes = [this](std::size_t n) {
    std::vector<uint8_t> v(n);
    for (auto& b : v) b = static_cast<uint8_t>(rng_());
    return v;
  };
  const auto kind = static_cast<Kind>(rng_() % static_cast<uint64_t>(Kind::kNum));
  if (by_channel_.empty() && kind < Kind::kBadHeader) {  // nothing recorded: junk only
    out = random_bytes(rng_() % 1400);
    return Kind::kNotLcm;
  }
  switch (kind) {
    case Kind::kReplay: {
      const Sample& s = pick();
      wrap(s.channel, s.payload, out);
      break;
    }
    case Kind::kTruncate: {
      const Sample& s = pick();
      std::vector<uint8_t> p(s.payload.begin(), s.payload.begin() + static_cast<long>(rng_() % (s.payload.size() + 1)));
      wrap(s.channel, p, out);
      break;
    }
    case Kind::kFlip: {
      const Sample& s = pick();
      std::vector<uint8_t> p = s.payload;
      for (int i = 0, n = 1 + static_cast<int>(rng_() % 8); i < n && !p.empty(); ++i) {
        p[rng_() % p.size()] ^= static_cast<uint8_t>(1u << (rng_() % 8));
      }
      wrap(s.channel, p, out);
      break;
    }
    case Kind::kCount: {
      const Sample& s = pick();
      std::vector<uint8_t> p = s.payload;
      const auto fields = count_fields(p.data(), static_cast<int>(p.size()));
      if (!fields.empty()) {
        const auto [off, n] = fields[rng_() % fields.size()];
        static const int64_t values[] = {-1, -32768, 0, 32767, 1 << 20, std::numeric_limits<int32_t>::max(), -1000000};
        const int64_t v = values[rng_() % (sizeof(values) / sizeof(values[0]))];
        for (int b = 0; b < n; ++b) p[static_cast<std::size_t>(off + b)] = static_cast<uint8_t>(v >> (8 * (n - 1 - b)));
      }
      wrap(s.channel, p, out);
      break;
    }
    case Kind::kNonFinite: {
      const Sample& s = pick();
      std::vector<uint8_t> p = s.payload;
      if (p.size() >= 16) {
        const double values[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                                 -std::numeric_limits<double>::infinity()};
        const double x = values[rng_() % 3];
        uint64_t bits = 0;
        std::memcpy(&bits, &x, 8);
        const std::size_t at = 8 + (rng_() % ((p.size() - 8) / 8)) * 8;
        for (int b = 0; b < 8; ++b) p[at + static_cast<std::size_t>(b)] = static_cast<uint8_t>(bits >> (8 * (7 - b)));
      }
      wrap(s.channel, p, out);
      break;
    }
    case Kind::kFingerprint: {
      const Sample& s = pick();
      std::vector<uint8_t> p = s.payload;
      for (std::size_t b = 0; b < 8 && b < p.size(); ++b) p[b] = static_cast<uint8_t>(rng_());
      wrap(s.channel, p, out);
      break;
    }
    case Kind::kRandomBody: {
      const Sample& s = pick();
      wrap(s.channel, random_bytes(rng_() % 1400), out);
      break;
    }
    case Kind::kBadHeader: {
      out = random_bytes(rng_() % 2 == 0 ? rng_() % 8 : 8 + rng_() % 200);
      if (out.size() >= 4) rpc::bus::wire::write_u32(out.data(), rpc::bus::wire::kMagicShort);
      for (std::size_t i = 8; i < out.size(); ++i) out[i] = static_cast<uint8_t>('A' + rng_() % 26);  // no NUL
      break;
    }
    case Kind::kFragment: {
      out = random_bytes(20 + rng_() % 1400);
      rpc::bus::wire::write_u32(out.data(), rpc::bus::wire::kMagicFragment);
      rpc::bus::wire::write_u32(out.data() + 4, static_cast<uint32_t>(rng_() % 4));
      rpc::bus::wire::write_u32(out.data() + 8, static_cast<uint32_t>(rng_() % 3 == 0 ? rng_() : rng_() % 200000));
      rpc::bus::wire::write_u32(out.data() + 12, static_cast<uint32_t>(rng_() % 200000));
      rpc::bus::wire::write_u16(out.data() + 16, static_cast<uint16_t>(rng_() % 8));
      rpc::bus::wire::write_u16(out.data() + 18, static_cast<uint16_t>(rng_() % 8));
      if (!by_channel_.empty() && rng_() % 2 == 0) {  // fragment 0 naming a real channel
        rpc::bus::wire::write_u16(out.data() + 16, 0);
        const std::string& ch = pick().channel;
        if (out.size() > 20 + ch.size()) {
          std::memcpy(out.data() + 20, ch.data(), ch.size());
          out[20 + ch.size()] = 0;
        }
      }
      break;
    }
    default:
      out = random_bytes(rng_() % 1400);
      return Kind::kNotLcm;
  }
  return kind;
}

}  // namespace rpc::fuzz
