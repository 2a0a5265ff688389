// Mutator: turns recorded LCM datagrams into hostile ones, the way a broken or malicious
// publisher would (the fault campaign, docs/reliability.md). Every datagram it makes is a whole
// UDP payload (LCM header included), in one of these classes:
//   kReplay      a recorded message, unchanged (a stray publisher repeating real traffic)
//   kTruncate    cut at a random length
//   kFlip        1..8 random bytes flipped
//   kCount       an array count of the message (found through its schema) set to a negative,
//                zero or huge value
//   kNonFinite   a random 8-byte aligned word after the fingerprint set to NaN / +-Inf
//   kFingerprint the 8-byte type fingerprint replaced
//   kRandomBody  random bytes of a random length on a recorded channel
//   kBadHeader   LC02 with a channel name that never ends, or fewer than 8 bytes
//   kFragment    LC03 fragments with inconsistent sizes, offsets, numbers and channels
//   kNotLcm      random bytes
// Deterministic for a seed.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace rpc::fuzz {

enum class Kind : uint8_t {
  kReplay, kTruncate, kFlip, kCount, kNonFinite, kFingerprint, kRandomBody, kBadHeader, kFragment, kNotLcm, kNum
};
const char* to_string(Kind k);

struct Sample {
  std::string channel;
  std::vector<uint8_t> payload;  ///< the LCM encoding (fingerprint first)
};

class Mutator {
 public:
  explicit Mutator(uint64_t seed);
  /// Adds a recorded message (kept per channel, the newest `per_channel`).
  void add(const std::string& channel, const uint8_t* data, int size, std::size_t per_channel = 8);
  std::size_t channels() const { return by_channel_.size(); }
  /// Writes the next hostile datagram into `out` and returns its class.
  Kind next(std::vector<uint8_t>& out);

 private:
  const Sample& pick();
  void wrap(const std::string& channel, const std::vector<uint8_t>& payload, std::vector<uint8_t>& out);
  std::mt19937_64 rng_;
  std::vector<std::vector<Sample>> by_channel_;
  uint32_t seq_ = 0;
};

/// The smallest valid encoding of the struct `type` ("operator_command_t"): its fingerprint, zero
/// numbers, empty strings, zero-length variable arrays, zeroed fixed arrays. Empty if unknown.
std::vector<uint8_t> zero_encoding(const std::string& type);

/// Byte offsets (in the encoding, fingerprint included) of the array-count members of a
/// message, found by walking it with its schema; empty when the type is unknown or malformed.
std::vector<std::pair<int, int>> count_fields(const uint8_t* data, int size);  ///< (offset, bytes)

}  // namespace rpc::fuzz
