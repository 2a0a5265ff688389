#include "rpc/bus/bus.hpp"

namespace rpc::bus {

const char* to_string(Reject r) {
  switch (r) {
    case Reject::kNotLcm: return "not-lcm";
    case Reject::kBadFragment: return "bad-fragment";
    case Reject::kTooLarge: return "too-large";
    case Reject::kFingerprint: return "wrong-type";
    case Reject::kMalformed: return "malformed";
    case Reject::kDecode: return "decode-error";
    case Reject::kHandler: return "handler-error";
    case Reject::kInvalid: return "invalid";
    case Reject::kStray: return "stray-source";
    case Reject::kCount: break;
  }
  return "?";
}

int64_t ChannelStats::total_rejected() const {
  int64_t n = 0;
  for (int64_t r : rejected) n += r;
  return n;
}

BusStats::BusStats() {
  entries_.push_back(std::make_unique<ChannelStats>());
  entries_.back()->channel = "*";
}

ChannelStats& BusStats::channel(std::string_view name) {
  for (auto& e : entries_) {
    if (e->channel == name) return *e;
  }
  entries_.push_back(std::make_unique<ChannelStats>());
  entries_.back()->channel = std::string(name);
  return *entries_.back();
}

int64_t BusStats::total_rejected() const {
  int64_t n = 0;
  for (const auto& e : entries_) n += e->total_rejected();
  return n;
}

void Bus::subscribe_raw(const std::string& channel, RawHandler handler) {
  ChannelStats* st = channel.empty() ? nullptr : &stats_.channel(channel);
  subs_.push_back(Sub{channel, std::move(handler), st});
  any_wildcard_ = any_wildcard_ || channel.empty();
  subscriptions_changed();
}

std::vector<std::string> Bus::subscribed_channels(bool* all) const {
  *all = any_wildcard_;
  std::vector<std::string> out;
  if (any_wildcard_) return out;
  for (const Sub& s : subs_) {
    bool seen = false;
    for (const auto& c : out) seen = seen || c == s.channel;
    if (!seen) out.push_back(s.channel);
  }
  return out;
}

bool Bus::wanted(std::string_view channel) const {
  if (any_wildcard_) return true;
  for (const Sub& s : subs_) {
    if (s.channel == channel) return true;
  }
  return false;
}

void Bus::dispatch(const RawMessage& m) {
  ChannelStats* counted = nullptr;
  for (Sub& s : subs_) {
    if (!s.channel.empty() && s.channel != m.channel) continue;
    ChannelStats* st = s.stats != nullptr ? s.stats : &stats_.channel(m.channel);
    if (st != counted) {
      ++st->received;
      counted = st;
    }
    try {
      s.handler(m);
    } catch (...) {
      stats_.count(*st, Reject::kHandler);
    }
  }
}

}  // namespace rpc::bus
