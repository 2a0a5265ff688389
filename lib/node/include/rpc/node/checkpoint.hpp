// Checkpoint: a small record a node keeps in shared memory (/dev/shm) so that the instance the
// supervisor restarts in its place can continue from it (the estimator's base position and
// velocity: a restarted estimator must not make the state jump mid-walk).
//
// write() is a seqlock store into a mapped page: memory writes only, no system call, no
// allocation (fit for a control tick). read() returns the last complete record and the wall time
// it was written, so a reader can refuse a stale one (another run, long ago). The file is named
// by the caller (process name + bus URL) and outlives the process on purpose; on a fresh boot
// /dev/shm is empty.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>

namespace rpc::node {

class CheckpointFile {
 public:
  /// Opens or creates /dev/shm/rpc-<name> of `size` payload bytes. Never throws: when shared
  /// memory is unavailable the checkpoint is disabled (writes and reads do nothing).
  CheckpointFile(const std::string& name, std::size_t size);
  ~CheckpointFile();
  CheckpointFile(const CheckpointFile&) = delete;
  CheckpointFile& operator=(const CheckpointFile&) = delete;

  bool enabled() const { return mem_ != nullptr; }
  void write(const void* data, std::size_t size);
  /// False when nothing complete was ever written (or disabled).
  bool read(void* data, std::size_t size, int64_t* wall_us) const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  void* mem_ = nullptr;
  std::size_t bytes_ = 0;
};

template <class T>
class Checkpoint {
  static_assert(std::is_trivially_copyable_v<T>, "a checkpoint holds plain data");

 public:
  explicit Checkpoint(const std::string& name) : file_(name, sizeof(T)) {}
  void write(const T& v) { file_.write(&v, sizeof(T)); }
  bool read(T& out, int64_t* wall_us) const { return file_.read(&out, sizeof(T), wall_us); }
  bool enabled() const { return file_.enabled(); }

 private:
  CheckpointFile file_;
};

/// A name for a node's checkpoint: its process name and a hash of its bus URL (two launches on
/// two URLs never share one).
std::string checkpoint_name(const std::string& process, const std::string& bus_url);

}  // namespace rpc::node
