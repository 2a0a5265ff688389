// LCM node: the only owner of an lcm::LCM handle in a process.
//
// Algorithm classes never see LCM: a process shell owns one LcmNode, feeds
// decoded messages to its algorithms and publishes their outputs.
//
//   LcmNode node(url);                                  // "" = LCM_DEFAULT_URL or LCM's default
//   auto& state = node.subscribe_latest<rpc::state_t>("STATE");
//   node.subscribe<rpc::operator_command_t>("OPERATOR", [&](const auto& m, const RxInfo&) {...});
//   while (!shutdown_requested()) { node.handle_timeout(10); if (state.fresh()) ... }
//   node.publish("JOINT_COMMAND", cmd);
//
// Every rpc message carries `seq`; a Latest<> subscription counts gaps in seq
// as dropped messages (a message lost by the transport or overwritten before
// it was consumed is a drop).
// Real-time safety: decoding allocates (LCM-generated std::vector fields), so
// handle_*() belongs to the process shell, not to an algorithm tick.
#pragma once

#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "rpc/runtime/clock.hpp"

namespace rpc::runtime {

/// Reception details handed to callbacks.
struct RxInfo {
  const std::string* channel = nullptr;
  int64_t recv_mono_us = 0;  // CLOCK_MONOTONIC at decode
  int64_t recv_lcm_utime = 0;  // LCM's receive timestamp
};

/// Latest value of a channel, with its age and sequence bookkeeping.
template <class Msg>
class Latest {
 public:
  bool has() const { return count_ > 0; }
  const Msg& get() const { return msg_; }
  /// Monotonic time since the newest message arrived [us]; huge if none.
  int64_t age_us(int64_t now_mono_us = mono_us()) const {
    return has() ? now_mono_us - recv_mono_us_ : INT64_MAX / 2;
  }
  int64_t count() const { return count_; }
  int64_t seq() const { return has() ? static_cast<int64_t>(msg_.seq) : -1; }
  /// Messages missing between consecutive seq values (seq going backwards, a
  /// restart of the publisher, resets the reference and is not counted).
  int64_t dropped() const { return dropped_; }
  /// True once per new message: the consumer calls `consume()` after using it.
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

class LcmNode {
 public:
  /// `url` empty: LCM_DEFAULT_URL from the environment, else LCM's default.
  /// Throws std::runtime_error naming the URL when LCM cannot start.
  explicit LcmNode(const std::string& url = "");
  ~LcmNode();
  LcmNode(const LcmNode&) = delete;
  LcmNode& operator=(const LcmNode&) = delete;

  template <class Msg>
  void publish(const std::string& channel, const Msg& msg) {
    if (lcm_->publish(channel, &msg) != 0) ++publish_errors_;
  }

  /// Calls `cb` for every message on `channel`.
  template <class Msg>
  void subscribe(const std::string& channel, std::function<void(const Msg&, const RxInfo&)> cb) {
    auto h = std::make_unique<Handler<Msg>>(std::move(cb));
    lcm_->subscribe(channel, &Handler<Msg>::handle, h.get());
    handlers_.push_back(std::move(h));
  }

  /// Keeps the newest message of `channel`. The reference stays valid for the
  /// node's lifetime.
  template <class Msg>
  Latest<Msg>& subscribe_latest(const std::string& channel) {
    auto latest = std::make_unique<LatestHolder<Msg>>();
    Latest<Msg>* raw = &latest->value;
    subscribe<Msg>(channel, [raw](const Msg& m, const RxInfo& rx) { raw->on_message(m, rx.recv_mono_us); });
    handlers_.push_back(std::move(latest));
    return *raw;
  }

  /// Handles at most one message, waiting up to `timeout_ms`. Returns 1 when a
  /// message was handled, 0 on timeout, -1 on error.
  int handle_timeout(int timeout_ms);
  /// Handles every message already queued (waits up to `first_timeout_ms` for
  /// the first one). Returns the number handled.
  int handle_pending(int first_timeout_ms = 0);

  int fileno() const { return lcm_->getFileno(); }
  const std::string& url() const { return url_; }
  int64_t publish_errors() const { return publish_errors_; }
  lcm::LCM& raw() { return *lcm_; }

 private:
  struct HandlerBase {
    virtual ~HandlerBase() = default;
  };
  template <class Msg>
  struct Handler : HandlerBase {
    explicit Handler(std::function<void(const Msg&, const RxInfo&)> f) : cb(std::move(f)) {}
    void handle(const lcm::ReceiveBuffer* rbuf, const std::string& channel, const Msg* msg) {
      RxInfo rx;
      rx.channel = &channel;
      rx.recv_mono_us = mono_us();
      rx.recv_lcm_utime = rbuf->recv_utime;
      cb(*msg, rx);
    }
    std::function<void(const Msg&, const RxInfo&)> cb;
  };
  template <class Msg>
  struct LatestHolder : HandlerBase {
    Latest<Msg> value;
  };

  std::string url_;
  std::unique_ptr<lcm::LCM> lcm_;
  std::vector<std::unique_ptr<HandlerBase>> handlers_;
  int64_t publish_errors_ = 0;
};

/// Resolves the URL a node would use: `url`, else $LCM_DEFAULT_URL, else
/// LCM's built-in default.
std::string resolve_lcm_url(const std::string& url);

}  // namespace rpc::runtime
