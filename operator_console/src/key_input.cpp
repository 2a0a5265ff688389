#include "rpc/operator_console/key_input.hpp"

namespace rpc::operator_console {
namespace {

InputAction submit(std::string line) { return {InputAction::Kind::kSubmit, std::move(line)}; }
InputAction notice(std::string text) { return {InputAction::Kind::kNotice, std::move(text)}; }

std::string key_name(int key) {
  if (key >= 33 && key < 127) return std::string("'") + static_cast<char>(key) + "'";
  return "code " + std::to_string(key);
}

}  // namespace

KeyInput::KeyInput(const CommandTable& table) : table_(table) {}

InputAction KeyInput::feed(int key) {
  if (key == kCtrlE) {
    if (mode_ == InputMode::kConfirmRelease) mode_ = InputMode::kKeys;
    return submit("estop");
  }
  switch (mode_) {
    case InputMode::kKeys:
      return feed_keys(key);
    case InputMode::kCommandLine:
      return feed_line(key);
    case InputMode::kConfirmRelease:
      return feed_confirm(key);
  }
  return {};
}

InputAction KeyInput::feed_keys(int key) {
  if (key == ':') {
    mode_ = InputMode::kCommandLine;
    line_.clear();
    return {};
  }
  const CommandSpec* spec = table_.find_key(key);
  if (spec == nullptr) {
    if (key == kEnter || key == kReturn || key == kEscape) return {};
    return notice("key " + key_name(key) + " is not bound (see KEYS; ':' for the command line)");
  }
  if (spec->needs_confirmation) {
    mode_ = InputMode::kConfirmRelease;
    return {};
  }
  return submit(spec->name);
}

InputAction KeyInput::feed_line(int key) {
  if (key == kEnter || key == kReturn) {
    mode_ = InputMode::kKeys;
    std::string line;
    line.swap(line_);
    if (line == "quit" || line == "q") return {InputAction::Kind::kQuit, ""};
    if (line.find_first_not_of(' ') == std::string::npos) return {};
    return submit(line);
  }
  if (key == kEscape) {
    mode_ = InputMode::kKeys;
    line_.clear();
    return {};
  }
  if (key == kBackspace || key == kCtrlH) {
    if (line_.empty()) {
      mode_ = InputMode::kKeys;
    } else {
      line_.pop_back();
    }
    return {};
  }
  if (key >= 32 && key < 127) line_.push_back(static_cast<char>(key));
  return {};
}

InputAction KeyInput::feed_confirm(int key) {
  mode_ = InputMode::kKeys;
  if (key == 'y' || key == 'Y') return submit("estop-release");
  return notice("e-stop release cancelled");
}

std::string KeyInput::prompt() const {
  switch (mode_) {
    case InputMode::kCommandLine:
      return ":" + line_;
    case InputMode::kConfirmRelease:
      return "RELEASE E-STOP? the robot leaves damping. press y to confirm, any other key cancels";
    case InputMode::kKeys:
      break;
  }
  return "";
}

}  // namespace rpc::operator_console
