#include "rpc/auth/auth.hpp"

#include <sodium.h>
#include <sys/stat.h>

#include <cstdio>
#include <ctime>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

namespace rpc::auth {
namespace {

int64_t realtime_us() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000 + ts.tv_nsec / 1000;
}

int64_t read_be64(const uint8_t* p) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | p[i];
  return static_cast<int64_t>(v);
}

void write_be64(uint8_t* p, int64_t x) {
  const auto v = static_cast<uint64_t>(x);
  for (int i = 0; i < 8; ++i) p[i] = static_cast<uint8_t>(v >> (8 * (7 - i)));
}

}  // namespace

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::kOk: return "authenticated";
    case Verdict::kUnsigned: return "unsigned";
    case Verdict::kBadMac: return "bad MAC";
    case Verdict::kReplayed: return "replayed (counter not increasing)";
    case Verdict::kStale: return "counter outside the clock window";
    case Verdict::kTooShort: return "too short for a MAC";
  }
  return "?";
}

Key load_key(const std::string& file) {
  if (sodium_init() < 0) throw std::runtime_error("libsodium failed to initialise");
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) {
    throw std::runtime_error(file + ": no such key file (make one with: ./rpc keygen " + file + ")");
  }
  if (!S_ISREG(st.st_mode)) throw std::runtime_error(file + ": not a regular file");
  if ((st.st_mode & 077) != 0) {
    char mode[8];
    std::snprintf(mode, sizeof(mode), "%03o", static_cast<unsigned>(st.st_mode & 0777));
    throw std::runtime_error(file + ": readable by group or others (mode " + mode + "); chmod 600 " + file);
  }
  std::ifstream in(file, std::ios::binary);
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < 32) throw std::runtime_error(file + ": a key needs at least 32 bytes, the file has " + std::to_string(bytes.size()));
  Key k;
  k.file = file;
  crypto_hash_sha256(k.bytes.data(), bytes.data(), bytes.size());
  return k;
}

std::array<uint8_t, kMacBytes> mac(const Key& key, std::string_view channel, const uint8_t* data, int size) {
  crypto_auth_hmacsha256_state st;
  crypto_auth_hmacsha256_init(&st, key.bytes.data(), key.bytes.size());
  crypto_auth_hmacsha256_update(&st, reinterpret_cast<const unsigned char*>(channel.data()), channel.size());
  const unsigned char zero = 0;
  crypto_auth_hmacsha256_update(&st, &zero, 1);
  crypto_auth_hmacsha256_update(&st, data, static_cast<unsigned long long>(size));
  std::array<uint8_t, kMacBytes> out{};
  crypto_auth_hmacsha256_final(&st, out.data());
  return out;
}

bool Signer::sign(std::string_view channel, uint8_t* encoded, int size) {
  if (size < 8 + kTrailerBytes) return false;
  const int64_t now = realtime_us();
  last_counter_ = now > last_counter_ ? now : last_counter_ + 1;
  write_be64(encoded + size - kTrailerBytes, last_counter_);
  const auto m = mac(key_, channel, encoded, size - kMacBytes);
  std::copy(m.begin(), m.end(), encoded + size - kMacBytes);
  return true;
}

Verdict Verifier::verify(std::string_view channel, const uint8_t* encoded, int size) {
  if (size < 8 + kTrailerBytes) return Verdict::kTooShort;
  const int64_t counter = read_be64(encoded + size - kTrailerBytes);
  if (counter == 0) return Verdict::kUnsigned;
  const auto m = mac(key_, channel, encoded, size - kMacBytes);
  if (sodium_memcmp(m.data(), encoded + size - kMacBytes, kMacBytes) != 0) return Verdict::kBadMac;
  if (counter <= last_counter_) return Verdict::kReplayed;
  const int64_t now = realtime_us();
  if (counter < now - max_skew_us_ || counter > now + max_skew_us_) return Verdict::kStale;
  last_counter_ = counter;
  return Verdict::kOk;
}

}  // namespace rpc::auth
