#include "rpc/bus/log_writer.hpp"

#include <time.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

namespace rpc::bus {
namespace {

constexpr uint32_t kSync = 0xEDA1DA01u;  // LCM log event sync word
constexpr std::size_t kHeader = 4 + 8 + 8 + 4 + 4;

void be32(uint8_t* p, uint32_t v) {
  for (int i = 3; i >= 0; --i, v >>= 8) p[i] = static_cast<uint8_t>(v);
}
void be64(uint8_t* p, uint64_t v) {
  for (int i = 7; i >= 0; --i, v >>= 8) p[i] = static_cast<uint8_t>(v);
}
int64_t mono_us() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000 + ts.tv_nsec / 1000;
}
void sleep_us(long us) {
  timespec ts{0, us * 1000};
  nanosleep(&ts, nullptr);
}

}  // namespace

LogWriter::LogWriter(const std::string& path, std::size_t ring_bytes) : path_(path), ring_(ring_bytes) {
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) throw std::runtime_error(path + ": cannot write the log: " + std::strerror(errno));
  std::setvbuf(file_, nullptr, _IOFBF, 1 << 20);
  writer_ = std::thread([this] { drain_loop(); });
}

LogWriter::~LogWriter() { close(); }

void LogWriter::append(std::string_view channel, const uint8_t* data, int size, int64_t utime) {
  const std::size_t need = kHeader + channel.size() + static_cast<std::size_t>(size);
  if (file_ == nullptr || need > ring_.capacity()) return;
  if (ring_.free_bytes() < need) {
    const int64_t t0 = mono_us();
    ++waits_;
    while (ring_.free_bytes() < need) sleep_us(200);
    waited_us_ += mono_us() - t0;
  }
  uint8_t hdr[kHeader];
  be32(hdr, kSync);
  be64(hdr + 4, static_cast<uint64_t>(events_));
  be64(hdr + 12, static_cast<uint64_t>(utime));
  be32(hdr + 20, static_cast<uint32_t>(channel.size()));
  be32(hdr + 24, static_cast<uint32_t>(size));
  uint64_t pos = ring_.head();
  ring_.put(pos, hdr, kHeader);
  ring_.put(pos, channel.data(), channel.size());
  if (size > 0) ring_.put(pos, data, static_cast<std::size_t>(size));
  ++events_;
  ring_.commit(pos);
}

std::size_t LogWriter::drain_once() {
  const std::size_t n = ring_.used_bytes();
  uint64_t tail = ring_.tail();
  std::size_t left = n;
  while (left > 0) {
    std::size_t k = 0;
    const uint8_t* p = ring_.span(tail, left, &k);
    std::fwrite(p, 1, k, file_);
    tail += k;
    left -= k;
    ring_.release(tail);
  }
  written_.fetch_add(static_cast<int64_t>(n), std::memory_order_relaxed);
  return n;
}

void LogWriter::drain_loop() {
  for (;;) {
    const bool last = closing_.load(std::memory_order_acquire);
    if (drain_once() == 0) {
      if (last) break;
      sleep_us(2000);
    }
  }
}

void LogWriter::close() {
  if (file_ == nullptr) return;
  closing_.store(true, std::memory_order_release);
  if (writer_.joinable()) writer_.join();
  std::fclose(file_);
  file_ = nullptr;
}

LogWriter::Stats LogWriter::stats() const {
  Stats s;
  s.events = events_;
  s.bytes = written_.load(std::memory_order_relaxed);
  s.waits = waits_;
  s.waited_us = waited_us_;
  return s;
}

}  // namespace rpc::bus
