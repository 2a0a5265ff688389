#include "rpc/node/checkpoint.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cstdio>

namespace rpc::node {
namespace {

// Mapped layout: [seq (atomic u64)][wall_us (i64)][size (u64)][payload].
struct Header {
  std::atomic<uint64_t> seq;
  int64_t wall_us;
  uint64_t size;
};
static_assert(std::atomic<uint64_t>::is_always_lock_free, "the seqlock needs a lock-free counter");

int64_t wall_now_us() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000 + ts.tv_nsec / 1000;
}

}  // namespace

CheckpointFile::CheckpointFile(const std::string& name, std::size_t size) : path_("/dev/shm/rpc-" + name) {
  bytes_ = sizeof(Header) + size;
  const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
  if (fd < 0) return;
  if (::ftruncate(fd, static_cast<off_t>(bytes_)) != 0) {
    ::close(fd);
    return;
  }
  void* m = ::mmap(nullptr, bytes_, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  ::close(fd);
  if (m == MAP_FAILED) return;
  mem_ = m;
  auto* h = static_cast<Header*>(mem_);
  if (h->size != size) {  // a new file, or another layout: start empty
    h->seq.store(0, std::memory_order_relaxed);
    h->size = size;
    h->wall_us = 0;
  }
}

CheckpointFile::~CheckpointFile() {
  if (mem_ != nullptr) ::munmap(mem_, bytes_);
}

void CheckpointFile::write(const void* data, std::size_t size) {
  if (mem_ == nullptr || sizeof(Header) + size != bytes_) return;
  auto* h = static_cast<Header*>(mem_);
  const uint64_t s = h->seq.load(std::memory_order_relaxed);
  h->seq.store(s | 1u, std::memory_order_relaxed);  // odd: writing
  std::atomic_thread_fence(std::memory_order_release);
  h->wall_us = wall_now_us();
  std::memcpy(static_cast<uint8_t*>(mem_) + sizeof(Header), data, size);
  h->seq.store((s | 1u) + 1u, std::memory_order_release);  // even: complete
}

bool CheckpointFile::read(void* data, std::size_t size, int64_t* wall_us) const {
  if (mem_ == nullptr || sizeof(Header) + size != bytes_) return false;
  const auto* h = static_cast<const Header*>(mem_);
  for (int attempt = 0; attempt < 100; ++attempt) {
    const uint64_t s0 = h->seq.load(std::memory_order_acquire);
    if (s0 == 0) return false;  // never written
    if (s0 & 1u) continue;      // a write in progress (a writer that died mid-write stays odd)
    const int64_t w = h->wall_us;
    std::memcpy(data, static_cast<const uint8_t*>(mem_) + sizeof(Header), size);
    std::atomic_thread_fence(std::memory_order_acquire);
    if (h->seq.load(std::memory_order_relaxed) == s0) {
      if (wall_us != nullptr) *wall_us = w;
      return true;
    }
  }
  return false;
}

std::string checkpoint_name(const std::string& process, const std::string& bus_url) {
  uint64_t h = 1469598103934665603ull;  // FNV-1a
  for (const char c : bus_url) h = (h ^ static_cast<uint8_t>(c)) * 1099511628211ull;
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(h));
  std::string safe;
  for (const char c : process) safe += (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-') ? c : '_';
  return safe + "-" + buf;
}

}  // namespace rpc::node
