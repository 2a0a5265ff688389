// Keyboard state machine of the console (no ncurses: key codes in, actions out).
//
// Modes:
//   keys          a table key sends its command (the line is its name);
//                 ':' opens the command line; 'R' (estop-release, which needs
//                 confirmation) asks "release e-stop? y/N"; other keys are
//                 reported as unbound.
//   command line  printable keys edit the line, Backspace erases (on an empty
//                 line it leaves), Esc cancels, Enter submits the line
//                 ("quit" / "q" quit instead).
//   confirm       'y' or 'Y' submits "estop-release"; any other key cancels.
// Ctrl-E engages the e-stop from every mode (SPACE types a space on the
// command line), without leaving the command line.
// Key codes: ASCII; Enter is '\n' or '\r', Backspace 127 or 8, Esc 27.
#pragma once

#include <string>

#include "rpc/operator_console/command_table.hpp"

namespace rpc::operator_console {

enum class InputMode { kKeys, kCommandLine, kConfirmRelease };

struct InputAction {
  enum class Kind { kNone, kSubmit, kNotice, kQuit };
  Kind kind = Kind::kNone;
  std::string text;  // kSubmit: the line to parse; kNotice: what to show
};

class KeyInput {
 public:
  static constexpr int kEnter = '\n';
  static constexpr int kReturn = '\r';
  static constexpr int kBackspace = 127;
  static constexpr int kCtrlH = 8;
  static constexpr int kEscape = 27;
  static constexpr int kCtrlE = 5;

  /// Keeps a reference: `table` must outlive the input.
  explicit KeyInput(const CommandTable& table);

  InputAction feed(int key);
  InputMode mode() const { return mode_; }
  const std::string& line() const { return line_; }
  /// The prompt row: ":<line>", the confirmation question, or "".
  std::string prompt() const;

 private:
  InputAction feed_keys(int key);
  InputAction feed_line(int key);
  InputAction feed_confirm(int key);

  const CommandTable& table_;
  InputMode mode_ = InputMode::kKeys;
  std::string line_;
};

}  // namespace rpc::operator_console
