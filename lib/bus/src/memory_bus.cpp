#include "rpc/bus/memory_bus.hpp"

#include <ctime>
#include <utility>

namespace rpc::bus {
namespace {
int64_t mono_us() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000 + ts.tv_nsec / 1000;
}
}  // namespace

MemoryBus::MemoryBus(Bus* mirror) : mirror_(mirror) {
  for (Slot& s : ring_) reserve(s);
  reserve(current_);
}

void MemoryBus::reserve(Slot& s) {
  s.channel.reserve(kChannelCapacity);
  s.data.reserve(kDataCapacity);
}

void MemoryBus::push(std::string_view channel, const uint8_t* data, int size, uint64_t source) {
  if (count_ == ring_.size()) {  // grow: unroll the ring into a larger one
    std::vector<Slot> bigger(ring_.size() * 2);
    for (std::size_t i = 0; i < count_; ++i) bigger[i] = std::move(ring_[(head_ + i) % ring_.size()]);
    for (std::size_t i = count_; i < bigger.size(); ++i) reserve(bigger[i]);
    ring_ = std::move(bigger);
    head_ = 0;
  }
  Slot& s = ring_[(head_ + count_) % ring_.size()];
  s.channel.assign(channel.data(), channel.size());
  s.data.assign(data, data + size);
  s.source = source;
  ++count_;
}

bool MemoryBus::publish_raw(std::string_view channel, const uint8_t* data, int size) {
  if (size < 0) return false;
  push(channel, data, size, 0);
  if (mirror_ != nullptr && !mirror_->publish_raw(channel, data, size)) ++publish_errors_;
  return true;
}

void MemoryBus::inject(std::string_view channel, const uint8_t* data, int size, uint64_t source) {
  if (size >= 0) push(channel, data, size, source);
}

int MemoryBus::handle(int64_t) {
  int n = 0;
  while (count_ > 0) {
    // Copy the message out of the ring first: handlers may publish (and grow the ring). Copies,
    // not swaps, so every buffer keeps the capacity it grew to (steady traffic: no allocation).
    current_.channel.assign(ring_[head_].channel);
    current_.data.assign(ring_[head_].data.begin(), ring_[head_].data.end());
    current_.source = ring_[head_].source;
    head_ = (head_ + 1) % ring_.size();
    --count_;
    if (wanted(current_.channel)) {
      dispatch(RawMessage{current_.channel, current_.data.data(), static_cast<int>(current_.data.size()), mono_us(),
                          current_.source});
      ++n;
    }
  }
  delivered_ += n;
  return n;
}

}  // namespace rpc::bus
