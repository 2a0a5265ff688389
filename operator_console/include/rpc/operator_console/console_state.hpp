// What the console knows: the newest PROCESS_STATUS of every process, the
// newest CONTROLLER_STATUS, the bridge mode from SENSORS, the commands it sent
// with their acknowledgements, and local refusals. Plain data fed by the
// process shell (times are CLOCK_MONOTONIC [us] of reception); ConsoleView
// renders it. No LCM, no ncurses: unit-testable.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <string>

#include "rpc/controller_status_t.hpp"
#include "rpc/operator_console/ack.hpp"
#include "rpc/operator_console/message_factory.hpp"
#include "rpc/process_status_t.hpp"

namespace rpc::operator_console {

struct ProcessEntry {
  rpc::process_status_t status{};
  int64_t recv_us = 0;
};

/// A sent message and what came back for it.
struct SentEntry {
  bool valid = false;
  Outgoing sent;
  int64_t sent_us = 0;
  Ack ack;
};

class ConsoleState {
 public:
  void on_process_status(const rpc::process_status_t& s, int64_t now_us);
  void on_controller_status(const rpc::controller_status_t& s, int64_t now_us);
  void on_bridge_mode(int8_t mode, int64_t robot_utime, int64_t now_us);
  void on_sent(const Outgoing& out, int64_t now_us);
  /// A line refused before publication (parser) or a UI notice.
  void on_refused(const std::string& line, const std::string& reason, int64_t now_us);
  void on_notice(const std::string& text, int64_t now_us);

  const std::map<std::string, ProcessEntry>& processes() const { return processes_; }
  bool has_controller() const { return controller_recv_us_ > 0; }
  const rpc::controller_status_t& controller() const { return controller_; }
  int64_t controller_recv_us() const { return controller_recv_us_; }
  bool has_bridge() const { return bridge_recv_us_ > 0; }
  int8_t bridge_mode() const { return bridge_mode_; }
  int64_t bridge_recv_us() const { return bridge_recv_us_; }
  int64_t robot_utime() const { return robot_utime_; }
  const SentEntry& last_command() const { return last_command_; }  // OPERATOR or ESTOP
  const SentEntry& last_gains() const { return last_gains_; }
  /// Newest first, at most kMaxEvents: "sent ...", "REFUSED ...", notices.
  const std::deque<std::string>& events() const { return events_; }
  const std::string& last_refusal() const { return last_refusal_; }

  static constexpr std::size_t kMaxEvents = 6;

 private:
  void push_event(std::string text);

  std::map<std::string, ProcessEntry> processes_;
  rpc::controller_status_t controller_{};
  int64_t controller_recv_us_ = 0;
  int8_t bridge_mode_ = 0;
  int64_t bridge_recv_us_ = 0;
  int64_t robot_utime_ = 0;
  SentEntry last_command_;
  SentEntry last_gains_;
  std::deque<std::string> events_;
  std::string last_refusal_;
};

}  // namespace rpc::operator_console
