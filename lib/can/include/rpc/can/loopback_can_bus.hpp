// In-process virtual CAN bus (user space, like a kernel vcan): every frame sent by one endpoint is
// delivered to every OTHER endpoint of the same bus, in send order. Used by unit tests and by
// single-process lockstep setups; it is a real transport, not a mock (no scripted behaviour).
//
// Each endpoint owns a fixed-capacity receive ring allocated at creation; a full ring drops the
// frame for that endpoint and counts it in that endpoint's rx_dropped. send() and receive() are
// thread-safe (one mutex per bus) and allocation-free; receive() with a timeout waits on a
// condition variable. stats() is read without the lock: read it from the thread using the
// endpoint or after the other threads joined. Lifetime: the bus must outlive its endpoints.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "rpc/can/can_transport.hpp"

namespace rpc::can {

class LoopbackCanBus {
 public:
  class Endpoint final : public CanTransport {
   public:
    ~Endpoint() override;
    Endpoint(const Endpoint&) = delete;
    Endpoint& operator=(const Endpoint&) = delete;

    bool send(const can_frame& frame) noexcept override;
    bool receive(can_frame& frame, int timeout_us) noexcept override;
    void setFilters(const std::vector<can_filter>& filters) override;
    int pollFd() const noexcept override { return -1; }
    const TransportStats& stats() const noexcept override { return stats_; }
    const std::string& name() const noexcept override { return name_; }
    /// Frames waiting in this endpoint's ring.
    std::size_t pending() const;

   private:
    friend class LoopbackCanBus;
    Endpoint(LoopbackCanBus& bus, std::string name, std::size_t capacity);
    void deliver(const can_frame& frame) noexcept;  // bus mutex held

    LoopbackCanBus& bus_;
    std::string name_;
    std::vector<can_frame> ring_;
    std::size_t head_ = 0;
    std::size_t count_ = 0;
    std::vector<can_filter> filters_;
    TransportStats stats_;
  };

  LoopbackCanBus() = default;
  LoopbackCanBus(const LoopbackCanBus&) = delete;
  LoopbackCanBus& operator=(const LoopbackCanBus&) = delete;

  /// Creates an endpoint with a receive ring of `capacity` frames (configure time).
  std::unique_ptr<Endpoint> connect(const std::string& name, std::size_t capacity = 1024);

 private:
  mutable std::mutex mutex_;
  std::condition_variable readable_;
  std::vector<Endpoint*> endpoints_;
};

}  // namespace rpc::can
