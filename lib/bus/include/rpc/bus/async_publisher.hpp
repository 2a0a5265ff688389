// AsyncPublisher: a Bus that only publishes, through a sender thread, on another Bus.
//
// Why: in an in-process launch every publication of the memory bus is mirrored on LCM (for
// lcm-logger, lcm-spy, the console, the viewer). A multicast send costs the publishing thread a
// system call and, on loopback, the delivery to every member socket (measured: ~13 % of the
// servo thread's time, three sends between SENSORS and JOINT_COMMAND). publish_raw() here copies
// the message into a preallocated ByteRing and returns, without a system call. The owner calls
// flush() when a burst is complete (InProcessHost: once per loop, after the servo chain's
// deliveries), which wakes the sender with one eventfd write if it sleeps; a ring a quarter full
// wakes it too, and it looks by itself every 20 ms. (Waking it on every publication cost as much
// as the sends it saved: an eventfd write and a cross-CPU wake-up per message.) The servo thread
// never waits: when the ring is
// full the message is not mirrored (dropped and counted in dropped(); the in-process log,
// rpc::bus::LogWriter, is the lossless record). The sender publishes in publication order.
//
// handle() delivers nothing (subscribe on the target directly); url() is the target's.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <thread>

#include "rpc/bus/bus.hpp"
#include "rpc/bus/byte_ring.hpp"

namespace rpc::bus {

class AsyncPublisher final : public Bus {
 public:
  /// `target` must outlive this object. Throws std::runtime_error when the eventfd fails.
  explicit AsyncPublisher(Bus& target, std::size_t ring_bytes = std::size_t{8} << 20);
  ~AsyncPublisher() override;  ///< close()

  bool publish_raw(std::string_view channel, const uint8_t* data, int size) override;
  int handle(int64_t) override { return 0; }
  std::string url() const override { return target_.url(); }

  /// Wakes the sender when something is queued (one eventfd write if it sleeps, else nothing).
  void flush();
  /// Sends everything queued, then stops the sender (idempotent; later publications drop).
  void close();
  int64_t queued_total() const { return queued_.load(std::memory_order_relaxed); }
  int64_t sent() const { return sent_.load(std::memory_order_relaxed); }
  int64_t dropped() const { return dropped_.load(std::memory_order_relaxed); }
  int64_t send_failures() const { return send_failures_.load(std::memory_order_relaxed); }

 private:
  void send_loop();
  void wake();
  bool send_one(std::vector<uint8_t>& scratch);

  Bus& target_;
  ByteRing ring_;
  int wake_fd_ = -1;
  std::atomic<bool> sleeping_{false};
  std::atomic<bool> closing_{false};
  std::atomic<int64_t> queued_{0}, sent_{0}, dropped_{0}, send_failures_{0};
  std::thread sender_;
};

}  // namespace rpc::bus
