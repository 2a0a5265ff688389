// Authenticated commands (issue 14): the messages that can move a robot — JOINT_COMMAND, ESTOP,
// OPERATOR, GAINS, TELEOP — end with
//     int64_t auth_counter;  byte auth_mac[32];
// auth_mac = HMAC-SHA256(key, channel || 0x00 || every encoded byte before auth_mac), so the MAC
// covers the fingerprint, the content, the counter and the channel it was sent on; auth_counter
// strictly increases per publisher: max(last + 1, CLOCK_REALTIME in us), so a restarted
// publisher keeps increasing it too.
// A Verifier accepts a message only if its MAC is right, its counter is larger than the last one
// it accepted on that channel, and within `max_skew` of its own CLOCK_REALTIME (what was signed
// before the verifier started cannot be replayed after it restarts). Verdicts are counted by the
// caller (rpc::bus::Reject::kInvalid with the verdict's name).
// Keys: a file of at least 32 bytes, readable by its owner only (mode 0600 or 0400); load_key()
// refuses anything else, naming the file. `./rpc keygen` makes one.
// Real-time safety: sign() and verify() neither allocate nor throw (libsodium, stack state).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace rpc::auth {

constexpr int kMacBytes = 32;
constexpr int kTrailerBytes = 8 + kMacBytes;  ///< auth_counter + auth_mac, the last members

struct Key {
  std::array<uint8_t, 32> bytes{};
  std::string file;
};

/// Throws std::runtime_error "<file>: <what>" (missing, not a regular file, group/other may read
/// it, shorter than 32 bytes). Longer keys are hashed to 32 bytes.
Key load_key(const std::string& file);

enum class Verdict : uint8_t { kOk, kUnsigned, kBadMac, kReplayed, kStale, kTooShort };
const char* to_string(Verdict v);

class Signer {
 public:
  explicit Signer(const Key& key) : key_(key) {}
  /// Fills the trailer of `encoded` (an encoding whose last members are auth_counter and
  /// auth_mac) for `channel`. False if it is too short to have one.
  bool sign(std::string_view channel, uint8_t* encoded, int size);

 private:
  Key key_;
  int64_t last_counter_ = 0;
};

class Verifier {
 public:
  explicit Verifier(const Key& key, double max_skew_s = 1.0) : key_(key), max_skew_us_(static_cast<int64_t>(max_skew_s * 1e6)) {}
  /// Checks one received encoding on `channel` (replay state per verifier: one per channel).
  Verdict verify(std::string_view channel, const uint8_t* encoded, int size);

 private:
  Key key_;
  int64_t max_skew_us_;
  int64_t last_counter_ = 0;
};

/// HMAC-SHA256(key, channel || 0 || data[0, size)) (exposed for tests).
std::array<uint8_t, kMacBytes> mac(const Key& key, std::string_view channel, const uint8_t* data, int size);

}  // namespace rpc::auth
