// LogWriter: an LCM event log (the format of lcm-logger, read by lcm-logplayer, lcm::LogFile and
// `./rpc log2mcap`) written from inside a process, losslessly.
//
// Why: a lockstep run goes as fast as the host allows, and an observer on a socket (lcm-logger)
// is then the one that falls behind: on a 2-core host an in-process humanoid walk at ~9x real
// time lost 0.3-4.5 % of its SENSORS / STATE / JOINT_COMMAND in lcm-logger's log (socket
// overflow while the logger was descheduled). The in-process supervisor therefore logs the
// memory bus itself through this class.
//
// append() (one producer thread) copies the event into a preallocated, prefaulted byte ring and
// returns; a writer thread drains the ring into the file. When the ring is full append() waits
// for the writer (counted in Stats: nothing is dropped; a simulated run just slows down). No
// allocation and no system call on append() while there is room.
#pragma once

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "rpc/bus/byte_ring.hpp"

namespace rpc::bus {

class LogWriter {
 public:
  struct Stats {
    int64_t events = 0;     ///< appended
    int64_t bytes = 0;      ///< written to the file (event headers included)
    int64_t waits = 0;      ///< appends that found the ring full and waited for the writer
    int64_t waited_us = 0;  ///< total time those appends waited
  };

  /// Creates (truncates) `path`; throws std::runtime_error naming it when it cannot.
  explicit LogWriter(const std::string& path, std::size_t ring_bytes = std::size_t{64} << 20);
  ~LogWriter();  ///< close()
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;

  /// One event: `utime` is its timestamp [us since the epoch] (lcm-logger's: the receive time).
  void append(std::string_view channel, const uint8_t* data, int size, int64_t utime);
  /// Drains everything appended, flushes and closes the file (idempotent).
  void close();
  Stats stats() const;
  const std::string& path() const { return path_; }

 private:
  void drain_loop();
  std::size_t drain_once();

  std::string path_;
  std::FILE* file_ = nullptr;
  ByteRing ring_;
  std::atomic<bool> closing_{false};
  std::atomic<int64_t> written_{0};
  int64_t events_ = 0, waits_ = 0, waited_us_ = 0;
  std::thread writer_;
};

}  // namespace rpc::bus
