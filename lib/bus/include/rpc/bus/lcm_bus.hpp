// LcmBus: the Bus between processes, on real LCM.
//
// udpm:// URLs (the default, "udpm://239.255.76.67:7667?ttl=0") speak LCM's UDP multicast wire
// protocol directly (lcm_wire.hpp) on sockets this object owns, interoperating with liblcm
// programs (lcm-logger, lcm-spy, lcm-logplayer, any generated-type client) in both directions.
// Doing the receive path here, rather than through liblcm, is what gives the guarantees the
// framework needs and liblcm 1.3.1 does not:
//   - datagrams are read in the calling thread (liblcm 1.3.1 reads in a thread of its own and
//     wakes the caller through a pipe: two wake-ups per message on the servo path);
//   - every datagram is checked before anything else happens: a non-LCM datagram, a bad
//     fragment or a message over max_message_bytes is dropped and counted, never decoded;
//   - a datagram on a channel nobody subscribed does not even wake the process: a socket filter
//     (classic BPF, rebuilt on every subscribe) drops, in the kernel, LC02 datagrams that do not
//     begin with a subscribed channel and its NUL. Everything else (fragments, datagrams that are
//     not LC02) still reaches the bus, to be reassembled or rejected and counted; a malformed
//     LC02 datagram is counted by the processes reading the channel it names, and by wildcard
//     subscribers (the filter is off for them: tools, the supervisor). On the servo path this matters:
//     every process of a multicast group receives every datagram, so without it the controller
//     (highest priority) would wake and preempt for SENSORS and GROUND_TRUTH it never reads.
//     LcmBusOptions::kernel_filter = false, or RPC_LCM_KERNEL_FILTER=0, turns it off;
//   - no exception ever crosses a C callback (liblcm's receive ring asserts when one does);
//   - the socket receive buffer is sized (recv_buf_size URL option, default 4 MiB, bounded by
//     net.core.rmem_max; as root SO_RCVBUFFORCE lifts that bound).
// Other URL schemes (memq://, file://, tcpq://) go through liblcm with raw subscriptions (the
// same validation and counting above them).
// URL options (udpm): ttl (0: this host only; 1: the LAN), recv_buf_size [bytes].
// Own messages are delivered to own subscribers like liblcm does, unless options.deliver_own is
// false (a mirror must not hear itself).
#pragma once

#include <memory>
#include <string>

#include "rpc/bus/bus.hpp"

namespace rpc::bus {

struct LcmBusOptions {
  bool deliver_own = true;
  uint32_t max_message_bytes = 1u << 20;  ///< larger (reassembled) messages are rejected
  int fragment_slots = 4;                  ///< messages reassembled at the same time
  bool kernel_filter = true;               ///< drop other channels in the kernel (udpm)
};

/// `url` empty: $LCM_DEFAULT_URL, else LCM's default.
std::string resolve_lcm_url(const std::string& url);

class LcmBus final : public Bus {
 public:
  /// Throws std::runtime_error naming the URL when it cannot start (bad URL, no multicast route).
  explicit LcmBus(const std::string& url = "", LcmBusOptions options = {});
  ~LcmBus() override;

  bool publish_raw(std::string_view channel, const uint8_t* data, int size) override;
  int handle(int64_t timeout_us) override;
  int fileno() const override;
  std::string url() const override { return url_; }
  /// Receive buffer the kernel granted [bytes] (udpm).
  int receive_buffer_bytes() const;
  /// Number of channels the kernel filter lets through (-1: no filter, every datagram arrives).
  int kernel_filter_channels() const;

  class Transport;

 private:
  void subscriptions_changed() override;
  std::string url_;
  std::unique_ptr<Transport> t_;
  int filter_channels_ = -1;
  friend class Transport;
};

}  // namespace rpc::bus
