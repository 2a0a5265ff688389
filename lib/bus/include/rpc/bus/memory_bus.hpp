// MemoryBus: the Bus of nodes that share one process. publish_raw() copies the payload into a
// FIFO queue; handle() delivers queued messages in publication order, including those published
// by the handlers it runs, until the queue is empty. So a lockstep chain (bridge -> estimator ->
// controller -> bridge) runs to completion inside one handle() call, deterministically: the
// order of deliveries depends only on the order of publications.
// Optional mirror: every publication is also sent on another Bus (an LcmBus), so lcm-logger and
// lcm-spy see the in-process traffic; inject() queues a message that came from outside (the
// mirror's subscribers) without mirroring it back.
// Storage: a ring of slots whose buffers keep their capacity, so steady traffic does not
// allocate; the ring grows when a burst outgrows it.
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "rpc/bus/bus.hpp"

namespace rpc::bus {

class MemoryBus final : public Bus {
 public:
  explicit MemoryBus(Bus* mirror = nullptr);

  bool publish_raw(std::string_view channel, const uint8_t* data, int size) override;
  /// Queues a message without mirroring it (`source`: its publisher, RawMessage::source).
  void inject(std::string_view channel, const uint8_t* data, int size, uint64_t source = 0);
  /// Delivers until the queue is empty; never waits (`timeout_us` is ignored).
  int handle(int64_t timeout_us) override;
  std::string url() const override { return mirror_ != nullptr ? "memory+" + mirror_->url() : "memory://"; }
  std::size_t queued() const { return count_; }
  int64_t delivered() const { return delivered_; }

 private:
  struct Slot {
    std::string channel;
    std::vector<uint8_t> data;
    uint64_t source = 0;
  };
  void push(std::string_view channel, const uint8_t* data, int size, uint64_t source);
  static constexpr std::size_t kChannelCapacity = 64;  ///< LCM's longest channel name
  static constexpr std::size_t kDataCapacity = 8192;   ///< every servo-rate message fits, and MPC_PLAN /
                                                         ///< MPC_REQUEST (~3 KB with the VI-MPC's joints)
  static void reserve(Slot& s);

  Bus* mirror_;
  std::vector<Slot> ring_ = std::vector<Slot>(64);
  std::size_t head_ = 0, count_ = 0;
  int64_t delivered_ = 0;
  Slot current_;
};

}  // namespace rpc::bus
