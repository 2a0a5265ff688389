// Bus: publish / subscribe of LCM messages between the nodes of the framework (the role of
// Drake's DrakeLcmInterface). Two implementations:
//   - LcmBus (lcm_bus.hpp): real LCM between processes: LCM's UDP multicast wire protocol, so
//     lcm-logger, lcm-spy and any liblcm program see and send the same traffic;
//   - MemoryBus (memory_bus.hpp): one process, a FIFO queue, optionally mirrored onto an LcmBus.
// Nodes publish and subscribe typed messages through typed.hpp (encode / validate / decode at
// the edge); libraries below the nodes never see a Bus.
//
// Rejections are counted per channel and reason (BusStats): what the transport refuses (not an
// LCM datagram, a bad fragment), what the schema refuses (wrong type, malformed encoding), what
// a handler throws (caught here: no exception ever crosses the transport), and what a node's own
// content check refuses (it calls stats().reject()). Nothing is dropped silently.
// Threading: one thread uses a Bus (publish, subscribe, handle). Handlers run inside handle().
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace rpc::bus {

enum class Reject : uint8_t {
  kNotLcm,       ///< transport: no LCM magic, a short header, a channel name without its NUL
  kBadFragment,  ///< transport: an inconsistent fragment, or an incomplete message evicted
  kTooLarge,     ///< transport: a message larger than the configured maximum
  kFingerprint,  ///< the payload encodes another type than the channel's
  kMalformed,    ///< the encoding fails schema validation (truncated, negative count, ...)
  kDecode,       ///< the generated decode threw or consumed another length
  kHandler,      ///< the subscriber's handler threw (caught and counted)
  kInvalid,      ///< the node refused the content (NaN/Inf, sizes, stale, unauthenticated)
  kStray,        ///< another publisher than the one a single-source channel is bound to
  kCount
};
constexpr std::size_t kNumRejects = static_cast<std::size_t>(Reject::kCount);
const char* to_string(Reject r);

/// Counters of one channel ("*" holds the transport's, before a channel is known).
struct ChannelStats {
  std::string channel;
  int64_t received = 0;  ///< messages handed to subscribers
  std::array<int64_t, kNumRejects> rejected{};
  int64_t source_changes = 0;  ///< single-source channels: rebinds to a new publisher
  int64_t total_rejected() const;
};

class BusStats {
 public:
  BusStats();
  /// The counters of `channel`, created when new (allocates: call at subscribe time; a node's
  /// tick uses the reference it got then).
  ChannelStats& channel(std::string_view name);
  ChannelStats& transport() { return *entries_.front(); }
  const std::vector<std::unique_ptr<ChannelStats>>& all() const { return entries_; }
  int64_t total_rejected() const;
  /// Bumped whenever anything is rejected (cheap change detection for status publishers).
  int64_t generation() const { return generation_; }
  void count(ChannelStats& c, Reject r) {
    ++c.rejected[static_cast<std::size_t>(r)];
    ++generation_;
  }

 private:
  std::vector<std::unique_ptr<ChannelStats>> entries_;
  int64_t generation_ = 0;
};

/// One received message: its channel and payload (the LCM encoding, fingerprint first).
struct RawMessage {
  std::string_view channel;
  const uint8_t* data = nullptr;
  int size = 0;
  int64_t recv_mono_us = 0;  ///< CLOCK_MONOTONIC at reception
  /// The publisher: udpm, the IPv4 address and UDP port its datagrams leave from
  /// ((addr << 16) | port, network order); 0 for this process's own bus or an unknown one.
  uint64_t source = 0;
};

using RawHandler = std::function<void(const RawMessage&)>;

class Bus {
 public:
  virtual ~Bus() = default;
  Bus() = default;
  Bus(const Bus&) = delete;
  Bus& operator=(const Bus&) = delete;

  /// Publishes a payload. Returns false when the transport failed (counted in publish_errors()).
  virtual bool publish_raw(std::string_view channel, const uint8_t* data, int size) = 0;
  /// Calls `handler` for every message on `channel` ("" = every channel, for tools). A handler
  /// that throws is counted as kHandler on its channel; the exception stops there.
  void subscribe_raw(const std::string& channel, RawHandler handler);
  /// Dispatches what has arrived, waiting up to `timeout_us` for the first message (0: do not
  /// wait, < 0: wait indefinitely). Returns the number of messages dispatched, -1 on error.
  virtual int handle(int64_t timeout_us) = 0;
  /// A descriptor that is readable when handle() has work (-1 when there is none).
  virtual int fileno() const { return -1; }
  virtual std::string url() const = 0;

  BusStats& stats() { return stats_; }
  const BusStats& stats() const { return stats_; }
  int64_t publish_errors() const { return publish_errors_; }
  /// Scratch space typed publishers encode into (grows, never shrinks).
  std::vector<uint8_t>& encode_buffer() { return encode_buffer_; }

 protected:
  /// True when some subscription wants `channel` (the transport drops the rest cheaply).
  bool wanted(std::string_view channel) const;
  /// Hands a message to its subscribers; never throws.
  void dispatch(const RawMessage& m);
  /// Called after every subscribe_raw (a transport that filters below the process refreshes).
  virtual void subscriptions_changed() {}
  /// The subscribed channels (empty and `*all = true` when a subscription takes every channel).
  std::vector<std::string> subscribed_channels(bool* all) const;
  int64_t publish_errors_ = 0;

 private:
  struct Sub {
    std::string channel;
    RawHandler handler;
    ChannelStats* stats;
  };
  std::vector<Sub> subs_;
  bool any_wildcard_ = false;
  BusStats stats_;
  std::vector<uint8_t> encode_buffer_;
};

}  // namespace rpc::bus
