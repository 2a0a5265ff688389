// EventQueue: messages that name the robot time at which they take effect (effect_utime of
// OPERATOR, GAINS, TELEOP, DISTURBANCE), held until the tick that reaches it, so a scripted
// event lands on the same tick in every run, over LCM or in one process, whatever the
// transport's timing. Due events come out in (effect time, arrival) order.
// Capacity is fixed at construction (slots preallocated; copying a message into a slot reuses
// its buffers), so push() and pop_due() do not allocate once messages of the usual size went
// through; a full queue refuses the event (push returns false: count it, say so).
#pragma once

#include <cstdint>
#include <vector>

namespace rpc::node {

template <class Msg>
class EventQueue {
 public:
  explicit EventQueue(std::size_t capacity = 32) : slots_(capacity) {}

  bool push(int64_t effect_utime, const Msg& m) {
    for (Slot& s : slots_) {
      if (s.used) continue;
      s.used = true;
      s.effect = effect_utime;
      s.order = next_order_++;
      s.msg = m;
      ++size_;
      return true;
    }
    return false;
  }

  /// Calls f(msg) for every event with effect_utime <= utime, earliest first. f may push.
  template <class F>
  void pop_due(int64_t utime, F&& f) {
    for (;;) {
      Slot* best = nullptr;
      for (Slot& s : slots_) {
        if (!s.used || s.effect > utime) continue;
        if (best == nullptr || s.effect < best->effect || (s.effect == best->effect && s.order < best->order)) best = &s;
      }
      if (best == nullptr) return;
      best->used = false;
      --size_;
      f(static_cast<const Msg&>(best->msg));
    }
  }

  std::size_t size() const { return size_; }
  std::size_t capacity() const { return slots_.size(); }

 private:
  struct Slot {
    bool used = false;
    int64_t effect = 0;
    int64_t order = 0;
    Msg msg{};
  };
  std::vector<Slot> slots_;
  int64_t next_order_ = 0;
  std::size_t size_ = 0;
};

}  // namespace rpc::node
