// ByteRing: a single-producer / single-consumer byte ring for handing data from a servo thread
// to a helper thread (LogWriter's file writer, AsyncPublisher's sender) without a lock, an
// allocation or a system call on the producer's side.
//
// Positions are monotonic byte counts (position = count % capacity), so "used" is head - tail
// and the two threads share only two atomics. The storage is allocated and zero-filled (so
// prefaulted) in the constructor.
// Producer: free_bytes(), put() at a local position that starts at head(), then commit() it.
// Consumer: used_bytes(), copy_out() / spans from tail(), then release() up to where it read.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace rpc::bus {

class ByteRing {
 public:
  explicit ByteRing(std::size_t capacity) : data_(capacity, 0) {}
  ByteRing(const ByteRing&) = delete;
  ByteRing& operator=(const ByteRing&) = delete;

  std::size_t capacity() const { return data_.size(); }

  // ---- producer ----
  uint64_t head() const { return head_.load(std::memory_order_relaxed); }
  std::size_t free_bytes() const {
    return data_.size() - static_cast<std::size_t>(head() - tail_.load(std::memory_order_acquire));
  }
  /// Copies n bytes at `pos` (across the end where needed) and advances `pos`. Not visible to
  /// the consumer before commit().
  void put(uint64_t& pos, const void* src, std::size_t n) {
    const auto* p = static_cast<const uint8_t*>(src);
    while (n > 0) {
      const std::size_t at = static_cast<std::size_t>(pos % data_.size());
      const std::size_t k = std::min(n, data_.size() - at);
      std::memcpy(data_.data() + at, p, k);
      p += k;
      n -= k;
      pos += k;
    }
  }
  /// Publishes everything put() up to `pos` (seq_cst: a consumer that then announces it sleeps
  /// is seen by the producer's next check, see AsyncPublisher).
  void commit(uint64_t pos) { head_.store(pos, std::memory_order_seq_cst); }

  // ---- consumer ----
  uint64_t tail() const { return tail_.load(std::memory_order_relaxed); }
  std::size_t used_bytes() const {
    return static_cast<std::size_t>(head_.load(std::memory_order_seq_cst) - tail());
  }
  /// Copies n bytes at `pos` out (across the end where needed) and advances `pos`.
  void copy_out(uint64_t& pos, void* dst, std::size_t n) const {
    auto* p = static_cast<uint8_t*>(dst);
    while (n > 0) {
      const std::size_t at = static_cast<std::size_t>(pos % data_.size());
      const std::size_t k = std::min(n, data_.size() - at);
      std::memcpy(p, data_.data() + at, k);
      p += k;
      n -= k;
      pos += k;
    }
  }
  /// The contiguous run of readable bytes at `pos` (at most n; shorter at the ring's end).
  const uint8_t* span(uint64_t pos, std::size_t n, std::size_t* len) const {
    const std::size_t at = static_cast<std::size_t>(pos % data_.size());
    *len = std::min(n, data_.size() - at);
    return data_.data() + at;
  }
  /// Frees everything before `pos` for the producer.
  void release(uint64_t pos) { tail_.store(pos, std::memory_order_release); }

 private:
  std::vector<uint8_t> data_;
  std::atomic<uint64_t> head_{0};  ///< bytes produced
  std::atomic<uint64_t> tail_{0};  ///< bytes consumed
};

}  // namespace rpc::bus
