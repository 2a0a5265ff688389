// LCM's UDP multicast wire format (lcm-proj.github.io, "UDP Multicast Protocol"), as LCM 1.3.1
// sends it (checked against liblcm's datagrams in tests/bus):
//   small message   "LC02" | seqno u32 | channel '\0' | payload          (whole datagram <= 65507 B)
//   fragment        "LC03" | seqno u32 | payload_size u32 | fragment_offset u32 |
//                   fragment_no u16 | fragments_in_msg u16 | [channel '\0' in fragment 0] | data
// All integers big-endian. fragment_offset is the offset of this fragment's data in the payload.
// Parsing never reads outside the datagram and never allocates; reassembly uses a fixed number of
// slots whose buffers keep their capacity (a flood of junk fragments costs a header check each).
#pragma once

#include <linux/filter.h>

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace rpc::bus::wire {

constexpr uint32_t kMagicShort = 0x4c433032;  // "LC02"
constexpr uint32_t kMagicFragment = 0x4c433033;  // "LC03"
constexpr int kMaxDatagram = 65507;            // largest UDP payload over IPv4
constexpr int kShortHeader = 8;
constexpr int kFragmentHeader = 20;
constexpr int kMaxChannel = 63;                // LCM's channel name limit

uint32_t read_u32(const uint8_t* p);
uint16_t read_u16(const uint8_t* p);
void write_u32(uint8_t* p, uint32_t v);
void write_u16(uint8_t* p, uint16_t v);

enum class Kind { kInvalid, kShort, kFragment };

struct Datagram {
  Kind kind = Kind::kInvalid;
  uint32_t seqno = 0;
  std::string_view channel;       ///< short messages and fragment 0
  const uint8_t* data = nullptr;  ///< payload (short) or this fragment's data
  int size = 0;
  // fragments
  uint32_t payload_size = 0;
  uint32_t fragment_offset = 0;
  uint16_t fragment_no = 0;
  uint16_t fragments = 0;
};

/// Parses one datagram; kind kInvalid when it is not a well-formed LCM datagram.
Datagram parse(const uint8_t* buf, int len);

/// A classic-BPF socket filter for a UDP socket (offsets from the UDP header, as the kernel runs
/// socket filters on UDP): it drops a datagram with the small-message magic ("LC02") that does
/// not begin with one of `channels` and its NUL, and accepts everything else — the listed
/// channels, fragments (their channel is only in fragment 0), datagrams too short for a header
/// and anything without the LC02 magic, so the receiver can reject and count it. Channels longer than kMaxChannel are ignored
/// (LCM cannot send them). Per channel, a length check and word compares of "name\0";
/// `all`: every channel passes (only the own-datagram check below is made).
/// With `own_port` != 0 it first drops the receiver's own datagrams: UDP source port `own_port`
/// (network order) from one of `own_addrs` (IPv4, network order) — a bus that must not hear
/// itself (an in-process mirror) then never even queues them.
std::vector<sock_filter> channel_filter(const std::vector<std::string>& channels, bool all = false,
                                        uint16_t own_port = 0, const std::vector<uint32_t>& own_addrs = {});

/// Reassembles fragmented messages from up to `slots` senders/messages at a time.
class FragmentAssembler {
 public:
  FragmentAssembler(int slots, uint32_t max_payload);

  enum class Result { kIncomplete, kComplete, kRejected, kTooLarge };
  /// Feeds a fragment from `sender` (an opaque 64-bit key, e.g. address and port). On kComplete
  /// `channel` and `payload` refer to the reassembled message until the next call.
  Result add(uint64_t sender, const Datagram& d, std::string_view& channel, const uint8_t*& payload,
             int& size);
  int64_t evicted() const { return evicted_; }

 private:
  struct Slot {
    bool used = false;
    uint64_t sender = 0;
    uint32_t seqno = 0;
    uint32_t payload_size = 0;
    uint16_t fragments = 0;
    uint16_t received = 0;
    uint32_t bytes = 0;
    uint64_t last_use = 0;
    char channel[kMaxChannel + 1] = {0};
    std::unique_ptr<uint8_t[]> buf;
    uint32_t capacity = 0;
    std::vector<uint8_t> seen;  ///< per fragment number (sized to the largest count seen)
  };
  std::vector<Slot> slots_;
  uint32_t max_payload_;
  uint64_t clock_ = 0;
  int64_t evicted_ = 0;
};

}  // namespace rpc::bus::wire
