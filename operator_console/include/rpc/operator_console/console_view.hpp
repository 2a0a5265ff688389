// Renders the console's state into a Frame (text + styles), independent of
// ncurses so it can be unit-tested.
//
// Sections, top to bottom: title with LCM URL and bridge mode (NORMAL good,
// DAMPING warn, E-STOP / FAULT alert, unknown dim), the process table from
// PROCESS_STATUS (name, state, rate, compute p99, deadline misses,
// dropped/rejected, age; age > stale_after → "STALE", alert), the controller
// (both state machines, WBC, QP, contact, CoM and DCM error |des - act| in cm,
// MPC velocity command, its last operator/gains acknowledgement), what this
// console sent and its ack (pending, ACCEPTED, REFUSED, no ack after
// ack_timeout), the newest events and refusals, the key help generated from
// the CommandTable, and the prompt. Lines are cut to `width`.
#pragma once

#include <cstdint>
#include <string>

#include "rpc/operator_console/command_table.hpp"
#include "rpc/operator_console/console_config.hpp"
#include "rpc/operator_console/console_state.hpp"
#include "rpc/operator_console/frame.hpp"
#include "rpc/operator_console/key_input.hpp"

namespace rpc::operator_console {

class ConsoleView {
 public:
  /// Keeps references: `table` and `config` must outlive the view.
  ConsoleView(const CommandTable& table, const ConsoleConfig& config, std::string lcm_url);

  Frame render(const ConsoleState& state, const KeyInput& input, int64_t now_us, int width) const;

 private:
  void title(Frame& f, const ConsoleState& s, int64_t now_us) const;
  void processes(Frame& f, const ConsoleState& s, int64_t now_us) const;
  void controller(Frame& f, const ConsoleState& s, int64_t now_us) const;
  void sent(Frame& f, const ConsoleState& s, int64_t now_us) const;
  void events(Frame& f, const ConsoleState& s) const;
  void help(Frame& f, int width) const;
  std::string sent_line(const char* label, const SentEntry& e, int64_t now_us, Style* style) const;

  const CommandTable& table_;
  const ConsoleConfig& config_;
  std::string lcm_url_;
};

}  // namespace rpc::operator_console
