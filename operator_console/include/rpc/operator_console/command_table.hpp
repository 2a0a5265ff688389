// The operator command table: the one source of truth shared by the
// interactive console (keys, on-screen help) and rpc_send (script form).
//
// Every entry names a command, its UI key, a help line, the channel it goes
// to and its payload:
//   OPERATOR (rpc.operator_command_t): command = name, values = `values`
//            (mpc-* entries carry a velocity increment [dvx m/s, dvy m/s,
//            dyaw rad/s]; every other entry carries no values);
//   ESTOP    (rpc.estop_t): engaged = `estop_engaged`.
// Gain updates (GAINS), hand targets (TELEOP) and absolute MPC velocities are not entries: they
// are the `set ...`, `hand ...` and `mpc-velocity ...` grammar of CommandParser. Entries with `needs_confirmation` (estop-release) are never
// sent by a single key press in the UI.
// The constructor checks that names and keys are unique (std::logic_error).
#pragma once

#include <string>
#include <vector>

#include "rpc/operator_console/console_config.hpp"

namespace rpc::operator_console {

enum class Channel { kOperator, kEstop, kGains, kTeleop };

/// LCM channel name: "OPERATOR", "ESTOP", "GAINS" or "TELEOP".
const char* channel_name(Channel c);

struct CommandSpec {
  std::string name;       // e.g. "walk-forward"
  int key = 0;            // UI key (ASCII code); 0: command line only
  std::string key_label;  // as shown in the help, e.g. "8", "SPACE"
  std::string help;       // one line
  std::string group;      // help section: locomotion, mpc, hands, sim, safety
  Channel channel = Channel::kOperator;
  std::vector<double> values;  // OPERATOR payload
  bool estop_engaged = false;  // ESTOP payload
  bool needs_confirmation = false;
};

class CommandTable {
 public:
  /// The paper's command set; mpc increments from `steps`.
  explicit CommandTable(const MpcSteps& steps = MpcSteps{});

  /// nullptr when unknown.
  const CommandSpec* find(const std::string& name) const;
  /// nullptr when no entry has this key (0 never matches).
  const CommandSpec* find_key(int key) const;
  const std::vector<CommandSpec>& all() const { return commands_; }
  /// Help sections in display order.
  std::vector<std::string> groups() const;

 private:
  void add(CommandSpec spec);
  std::vector<CommandSpec> commands_;
};

}  // namespace rpc::operator_console
