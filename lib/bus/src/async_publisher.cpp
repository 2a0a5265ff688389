#include "rpc/bus/async_publisher.hpp"

#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace rpc::bus {
namespace {

// Record: u32 payload size, u16 channel length, channel, payload (host byte order: one process).
constexpr std::size_t kRecordHeader = 4 + 2;
// Without a flush() the sender still looks every kIdlePollMs.
constexpr int kIdlePollMs = 20;

}  // namespace

AsyncPublisher::AsyncPublisher(Bus& target, std::size_t ring_bytes) : target_(target), ring_(ring_bytes) {
  wake_fd_ = ::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  if (wake_fd_ < 0) throw std::runtime_error(std::string("AsyncPublisher: eventfd: ") + std::strerror(errno));
  sender_ = std::thread([this] { send_loop(); });
}

AsyncPublisher::~AsyncPublisher() {
  close();
  ::close(wake_fd_);
}

bool AsyncPublisher::publish_raw(std::string_view channel, const uint8_t* data, int size) {
  if (size < 0 || channel.size() > 0xFFFF || closing_.load(std::memory_order_relaxed)) return false;
  const std::size_t need = kRecordHeader + channel.size() + static_cast<std::size_t>(size);
  if (ring_.free_bytes() < need) {
    dropped_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  const auto n = static_cast<uint32_t>(size);
  const auto c = static_cast<uint16_t>(channel.size());
  uint64_t pos = ring_.head();
  ring_.put(pos, &n, sizeof n);
  ring_.put(pos, &c, sizeof c);
  ring_.put(pos, channel.data(), channel.size());
  if (size > 0) ring_.put(pos, data, n);
  ring_.commit(pos);  // seq_cst, before the sleeping_ check in wake()
  queued_.fetch_add(1, std::memory_order_relaxed);
  if (ring_.used_bytes() > ring_.capacity() / 4) wake();  // else at flush() (or the sender's timeout)
  return true;
}

void AsyncPublisher::flush() {
  if (ring_.used_bytes() > 0) wake();
}

void AsyncPublisher::wake() {
  if (sleeping_.load(std::memory_order_seq_cst) && sleeping_.exchange(false, std::memory_order_seq_cst)) {
    const uint64_t one = 1;
    [[maybe_unused]] const ssize_t w = ::write(wake_fd_, &one, sizeof one);  // nonblocking
  }
}

bool AsyncPublisher::send_one(std::vector<uint8_t>& scratch) {
  if (ring_.used_bytes() < kRecordHeader) return false;
  uint64_t pos = ring_.tail();
  uint32_t n = 0;
  uint16_t c = 0;
  ring_.copy_out(pos, &n, sizeof n);
  ring_.copy_out(pos, &c, sizeof c);
  char channel[0x10000];
  ring_.copy_out(pos, channel, c);
  if (scratch.size() < n) scratch.resize(n);  // the sender's thread, not the servo thread
  ring_.copy_out(pos, scratch.data(), n);
  ring_.release(pos);
  if (target_.publish_raw(std::string_view(channel, c), scratch.data(), static_cast<int>(n))) {
    sent_.fetch_add(1, std::memory_order_relaxed);
  } else {
    send_failures_.fetch_add(1, std::memory_order_relaxed);
  }
  return true;
}

void AsyncPublisher::send_loop() {
  std::vector<uint8_t> scratch(64 * 1024);
  for (;;) {
    while (send_one(scratch)) {
    }
    if (closing_.load(std::memory_order_acquire)) {
      if (ring_.used_bytes() == 0) break;
      continue;
    }
    // Announce the sleep, then look again: a publication committed before the announcement is
    // seen here; one committed after it sees sleeping_ and writes the eventfd.
    sleeping_.store(true, std::memory_order_seq_cst);
    if (ring_.used_bytes() > 0 || closing_.load(std::memory_order_acquire)) {
      sleeping_.store(false, std::memory_order_relaxed);
      continue;
    }
    pollfd p{wake_fd_, POLLIN, 0};
    ::poll(&p, 1, kIdlePollMs);  // woken by flush(), a quarter-full ring or close()
    uint64_t v = 0;
    [[maybe_unused]] const ssize_t r = ::read(wake_fd_, &v, sizeof v);
    sleeping_.store(false, std::memory_order_relaxed);
  }
}

void AsyncPublisher::close() {
  if (closing_.exchange(true)) {
    if (sender_.joinable()) sender_.join();
    return;
  }
  const uint64_t one = 1;
  [[maybe_unused]] const ssize_t w = ::write(wake_fd_, &one, sizeof one);
  if (sender_.joinable()) sender_.join();
}

}  // namespace rpc::bus
