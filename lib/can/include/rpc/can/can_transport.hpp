// Abstract CAN transport: moves Linux `struct can_frame` (16 bytes, linux/can.h) between the
// bridge and the motors. Implementations: CanSocket (kernel SocketCAN raw socket), UdpCanTransport
// (user-space, UDP datagrams carrying the same 16-byte structs) and LoopbackCanBus endpoints
// (in-process virtual bus).
//
// Semantics shared by all implementations:
//  - send() never blocks: it returns false (and counts tx_dropped) when the queue is full.
//  - receive(frame, timeout_us) returns the next data frame that passes the filters; it waits at
//    most timeout_us microseconds (0 = do not wait). Error frames are counted, never returned.
//  - Filters use SocketCAN semantics: a frame passes if (frame.can_id & mask) == (id & mask) for
//    any filter; an empty filter list passes everything.
// Real-time safety: send()/receive() are allocation-free; setFilters() may allocate (configure
// time only). One thread per transport object unless an implementation says otherwise.
#pragma once

#include <linux/can.h>

#include <cstdint>
#include <string>
#include <vector>

namespace rpc::can {

struct TransportStats {
  std::uint64_t tx_frames = 0;     ///< frames handed to the medium
  std::uint64_t tx_dropped = 0;    ///< send() refused: queue full / would block
  std::uint64_t tx_errors = 0;     ///< other send failures
  std::uint64_t rx_frames = 0;     ///< data frames returned by receive()
  std::uint64_t rx_filtered = 0;   ///< frames discarded by software filters
  std::uint64_t rx_malformed = 0;  ///< wrong datagram size / dlc > 8
  std::uint64_t rx_dropped = 0;  ///< frames the medium reports it dropped (SO_RXQ_OVFL, ring full)
  std::uint64_t rx_errors = 0;   ///< receive failures
  std::uint64_t error_frames = 0;  ///< CAN error frames seen (bus-off, error passive, ...)
};

class CanTransport {
 public:
  virtual ~CanTransport() = default;

  /// Queues one frame without blocking. Returns false if it could not be queued.
  virtual bool send(const can_frame& frame) noexcept = 0;
  /// Receives one data frame, waiting up to timeout_us (0 = poll once). False on timeout.
  virtual bool receive(can_frame& frame, int timeout_us) noexcept = 0;
  /// Replaces the receive filters (configure time).
  virtual void setFilters(const std::vector<can_filter>& filters) = 0;
  /// File descriptor usable with poll(2) for readability, or -1 if the transport has none.
  virtual int pollFd() const noexcept = 0;
  virtual const TransportStats& stats() const noexcept = 0;
  virtual const std::string& name() const noexcept = 0;
};

/// SocketCAN filter semantics in software (empty list passes everything; CAN_INV_FILTER honoured).
bool passesFilters(const std::vector<can_filter>& filters, canid_t id) noexcept;

}  // namespace rpc::can
