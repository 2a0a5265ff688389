// Test helper: a small facade over a real rpc::bus::LcmBus with the calls the process tests make
// (typed subscribe with reception info, latest-value subscriptions, publish, handle with a
// millisecond timeout). Tests talk real LCM to real processes through it.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "rpc/bus/lcm_bus.hpp"
#include "rpc/bus/typed.hpp"
#include "rpc/runtime/clock.hpp"

namespace rpc::test {

struct RxInfo {
  const std::string* channel = nullptr;
  int64_t recv_mono_us = 0;
};

class LcmNode {
 public:
  explicit LcmNode(const std::string& url = "") : bus_(url) {}

  template <class Msg>
  void publish(const std::string& channel, const Msg& m) {
    rpc::bus::publish(bus_, channel, m);
  }
  template <class Msg>
  void subscribe(const std::string& channel, std::function<void(const Msg&, const RxInfo&)> cb,
                 rpc::bus::SourcePolicy policy = {}) {
    auto name = std::make_shared<std::string>(channel);
    rpc::bus::subscribe<Msg>(
        bus_, channel, [cb, name](const Msg& m, const rpc::bus::RawMessage& raw) { cb(m, RxInfo{name.get(), raw.recv_mono_us}); },
        policy);
  }
  template <class Msg>
  rpc::bus::Latest<Msg>& subscribe_latest(const std::string& channel) {
    auto l = rpc::bus::subscribe_latest<Msg>(bus_, channel);
    keep_.push_back(l);
    return *l;
  }
  /// Dispatches what arrives within `timeout_ms`. Returns the number handled.
  int handle_timeout(int timeout_ms) { return bus_.handle(static_cast<int64_t>(timeout_ms) * 1000); }
  int handle_pending(int first_timeout_ms = 0) { return handle_timeout(first_timeout_ms); }
  std::string url() const { return bus_.url(); }
  rpc::bus::LcmBus& bus() { return bus_; }

 private:
  rpc::bus::LcmBus bus_;
  std::vector<std::shared_ptr<void>> keep_;
};

}  // namespace rpc::test
