// Typed publish / subscribe over a Bus, for lcm-gen generated message types.
//
//   rpc::bus::publish(bus, "JOINT_COMMAND", cmd);
//   rpc::bus::subscribe<rpc::sensors_t>(bus, "SENSORS", [&](const rpc::sensors_t& s) { ... });
//   auto& latest = rpc::bus::subscribe_latest<rpc::ground_truth_t>(bus, "GROUND_TRUTH");
//
// Every received payload is validated against the message schema (rpc::schema) BEFORE the
// generated decode() runs: a wrong fingerprint counts as kFingerprint, a malformed encoding
// (truncated, negative or oversized array count, bad string, trailing bytes) as kMalformed, and
// the handler never sees either. Decoding reuses one message object per subscription, so a
// steady stream of same-sized messages decodes without allocation. NOTE: lcm-gen's decode leaves
// a vector untouched when its count is 0, so handlers must read the count fields (num_joints ...)
// rather than vector sizes.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "rpc/bus/bus.hpp"
#include "rpc/schema/schema.hpp"

namespace rpc::bus {

/// Encodes `msg` into the bus's scratch buffer and publishes it.
template <class Msg>
bool publish(Bus& bus, std::string_view channel, const Msg& msg) {
  auto& buf = bus.encode_buffer();
  const int size = msg.getEncodedSize();
  if (buf.size() < static_cast<std::size_t>(size)) buf.resize(static_cast<std::size_t>(size));
  if (msg.encode(buf.data(), 0, size) != size) return false;
  return bus.publish_raw(channel, buf.data(), size);
}

/// The schema of a generated type (throws std::logic_error if the type is not in lcmtypes/).
template <class Msg>
const rpc::schema::Struct& schema_of() {
  static const rpc::schema::Struct* s = [] {
    const auto* found = rpc::schema::Registry::builtin().by_fingerprint(Msg::getHash());
    if (found == nullptr) throw std::logic_error(std::string("no schema for ") + Msg::getTypeName());
    return found;
  }();
  return *s;
}

/// Validates and decodes `raw` into `out`. On failure counts the reason on `stats` and returns
/// false. Never throws.
template <class Msg>
bool decode_checked(const RawMessage& raw, Msg& out, BusStats& stats, ChannelStats& ch) {
  const rpc::schema::Check c = rpc::schema::validate(schema_of<Msg>(), raw.data, raw.size);
  if (!c.ok()) {
    stats.count(ch, c.fault == rpc::schema::Fault::kFingerprint ? Reject::kFingerprint : Reject::kMalformed);
    return false;
  }
  try {
    if (out.decode(raw.data, 0, raw.size) != raw.size) {
      stats.count(ch, Reject::kDecode);
      return false;
    }
  } catch (...) {
    stats.count(ch, Reject::kDecode);
    return false;
  }
  return true;
}

/// Who may publish on a channel. `single`: the channel is bound to its first publisher (a servo
/// input: SENSORS to the estimator, STATE to the controller, JOINT_COMMAND to the bridge);
/// messages from any other source are rejected as kStray before they are even validated, while
/// the bound publisher keeps talking. When it has been silent for `rebind_after_us` (a restarted
/// bridge or controller comes back from a new socket), the next publisher is bound instead
/// (counted in ChannelStats::source_changes).
struct SourcePolicy {
  bool single = false;
  int64_t rebind_after_us = 100000;
};

/// The servo inputs' policy: one publisher, rebound after 100 ms of its silence.
inline constexpr SourcePolicy kOnePublisher{true, 100000};

/// The binding of a single-source channel (SourcePolicy::single). Allocation-free.
class SourceLock {
 public:
  explicit SourceLock(SourcePolicy p) : p_(p) {}
  /// True when `raw` may be used; false when it is stray (the caller counts it).
  bool admit(const RawMessage& raw, ChannelStats& ch) {
    if (!p_.single) return true;
    if (bound_ && raw.source != source_ && raw.recv_mono_us - last_us_ <= p_.rebind_after_us) return false;
    if (bound_ && raw.source != source_) ++ch.source_changes;
    bound_ = true;
    source_ = raw.source;
    last_us_ = raw.recv_mono_us;
    return true;
  }

 private:
  SourcePolicy p_;
  bool bound_ = false;
  uint64_t source_ = 0;
  int64_t last_us_ = 0;
};

/// Calls `cb(msg, raw)` for every valid `Msg` on `channel` (from its one publisher when
/// `policy.single`).
template <class Msg, class Callback>
void subscribe(Bus& bus, const std::string& channel, Callback cb, SourcePolicy policy = {}) {
  auto holder = std::make_shared<Msg>();
  ChannelStats* ch = &bus.stats().channel(channel);
  BusStats* stats = &bus.stats();
  (void)schema_of<Msg>();  // fail at subscribe time, not in the loop
  bus.subscribe_raw(channel, [holder, ch, stats, lock = SourceLock(policy), cb = std::move(cb)](const RawMessage& raw) mutable {
    if (!lock.admit(raw, *ch)) {
      stats->count(*ch, Reject::kStray);
      return;
    }
    if (!decode_checked(raw, *holder, *stats, *ch)) return;
    if constexpr (std::is_invocable_v<Callback&, const Msg&, const RawMessage&>) {
      cb(*holder, raw);
    } else {
      cb(*holder);
    }
  });
}

/// Newest valid message of a channel with its arrival time and seq bookkeeping.
template <class Msg>
class Latest {
 public:
  bool has() const { return count_ > 0; }
  const Msg& get() const { return msg_; }
  int64_t count() const { return count_; }
  int64_t seq() const { return has() ? static_cast<int64_t>(msg_.seq) : -1; }
  int64_t recv_mono_us() const { return recv_mono_us_; }
  /// Monotonic time since the newest message arrived [us]; huge if none.
  int64_t age_us(int64_t now_mono_us) const { return has() ? now_mono_us - recv_mono_us_ : INT64_MAX / 2; }
  /// Messages missing between consecutive seq values (a seq going backwards, a restarted
  /// publisher, resets the reference and is not counted).
  int64_t dropped() const { return dropped_; }
  bool fresh() const { return fresh_; }
  void consume() { fresh_ = false; }
  void on_message(const Msg& m, int64_t now_us) {
    if (count_ > 0 && m.seq > last_seq_ + 1) dropped_ += m.seq - last_seq_ - 1;
    last_seq_ = m.seq;
    msg_ = m;
    recv_mono_us_ = now_us;
    ++count_;
    fresh_ = true;
  }

 private:
  Msg msg_{};
  int64_t recv_mono_us_ = 0;
  int64_t count_ = 0;
  int64_t last_seq_ = -1;
  int64_t dropped_ = 0;
  bool fresh_ = false;
};

/// A Latest<Msg> fed by `channel`; the reference stays valid while the returned owner lives.
template <class Msg>
std::shared_ptr<Latest<Msg>> subscribe_latest(Bus& bus, const std::string& channel) {
  auto latest = std::make_shared<Latest<Msg>>();
  subscribe<Msg>(bus, channel, [latest](const Msg& m, const RawMessage& raw) { latest->on_message(m, raw.recv_mono_us); });
  return latest;
}

}  // namespace rpc::bus
