#include "rpc/can/loopback_can_bus.hpp"

#include <algorithm>
#include <chrono>

namespace rpc::can {

std::unique_ptr<LoopbackCanBus::Endpoint> LoopbackCanBus::connect(const std::string& name,
                                                                  std::size_t capacity) {
  std::unique_ptr<Endpoint> ep(new Endpoint(*this, name, capacity));
  std::lock_guard<std::mutex> lock(mutex_);
  endpoints_.reserve(endpoints_.size() + 1);
  endpoints_.push_back(ep.get());
  return ep;
}

LoopbackCanBus::Endpoint::Endpoint(LoopbackCanBus& bus, std::string name, std::size_t capacity)
    : bus_(bus), name_(std::move(name)), ring_(capacity == 0 ? 1 : capacity) {}

LoopbackCanBus::Endpoint::~Endpoint() {
  std::lock_guard<std::mutex> lock(bus_.mutex_);
  auto& eps = bus_.endpoints_;
  eps.erase(std::remove(eps.begin(), eps.end(), this), eps.end());
}

void LoopbackCanBus::Endpoint::deliver(const can_frame& frame) noexcept {
  if (!passesFilters(filters_, frame.can_id)) {
    ++stats_.rx_filtered;
    return;
  }
  if (count_ == ring_.size()) {
    ++stats_.rx_dropped;
    return;
  }
  ring_[(head_ + count_) % ring_.size()] = frame;
  ++count_;
}

bool LoopbackCanBus::Endpoint::send(const can_frame& frame) noexcept {
  {
    std::lock_guard<std::mutex> lock(bus_.mutex_);
    for (Endpoint* ep : bus_.endpoints_) {
      if (ep != this) ep->deliver(frame);
    }
    ++stats_.tx_frames;
  }
  bus_.readable_.notify_all();
  return true;
}

bool LoopbackCanBus::Endpoint::receive(can_frame& frame, int timeout_us) noexcept {
  std::unique_lock<std::mutex> lock(bus_.mutex_);
  if (count_ == 0 && timeout_us > 0) {
    bus_.readable_.wait_for(lock, std::chrono::microseconds(timeout_us),
                            [this] { return count_ > 0; });
  }
  if (count_ == 0) return false;
  frame = ring_[head_];
  head_ = (head_ + 1) % ring_.size();
  --count_;
  ++stats_.rx_frames;
  return true;
}

void LoopbackCanBus::Endpoint::setFilters(const std::vector<can_filter>& filters) {
  std::lock_guard<std::mutex> lock(bus_.mutex_);
  filters_ = filters;
}

std::size_t LoopbackCanBus::Endpoint::pending() const {
  std::lock_guard<std::mutex> lock(bus_.mutex_);
  return count_;
}

}  // namespace rpc::can
