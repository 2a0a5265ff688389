// SocketCAN transport: a raw PF_CAN / SOCK_RAW / CAN_RAW socket bound to one interface (can0,
// vcan0, ...). Nonblocking; receive waits with ppoll(2) for at most the given timeout.
//
// - Error frames are enabled (CAN_RAW_ERR_FILTER = CAN_ERR_MASK), counted in stats().error_frames
//   and never returned by receive(); the last error class is kept in lastErrorClass().
// - The kernel's receive-queue overflow counter (SO_RXQ_OVFL) is reported as stats().rx_dropped.
// - Filters are installed in the kernel (CAN_RAW_FILTER).
// - Frames this socket sends are not received by itself; other sockets on the same interface
//   (including on vcan) receive them.
// Construction throws CanError with a clear message; in particular when the kernel has no CAN
// support (socket() fails with EAFNOSUPPORT), the message says so and names the alternatives.
// Real-time safety: send()/receive() are allocation-free system calls; send() is also
// async-signal-safe (it is a single send(2)).
#pragma once

#include <string>
#include <vector>

#include "rpc/can/can_transport.hpp"

namespace rpc::can {

class CanSocket final : public CanTransport {
 public:
  /// Opens and binds a raw CAN socket on `interface_name`. Throws CanError.
  explicit CanSocket(const std::string& interface_name);
  ~CanSocket() override;
  CanSocket(const CanSocket&) = delete;
  CanSocket& operator=(const CanSocket&) = delete;

  bool send(const can_frame& frame) noexcept override;
  bool receive(can_frame& frame, int timeout_us) noexcept override;
  void setFilters(const std::vector<can_filter>& filters) override;
  int pollFd() const noexcept override { return fd_; }
  const TransportStats& stats() const noexcept override { return stats_; }
  const std::string& name() const noexcept override { return name_; }

  /// can_id of the last error frame (CAN_ERR_* class bits), 0 if none seen.
  canid_t lastErrorClass() const noexcept { return last_error_class_; }

  /// True if this kernel can create PF_CAN raw sockets (probe; opens and closes one).
  static bool kernelSupportsCan() noexcept;

 private:
  bool readOne(can_frame& frame) noexcept;

  std::string name_;
  int fd_ = -1;
  TransportStats stats_;
  canid_t last_error_class_ = 0;
};

}  // namespace rpc::can
