// One rendered screen: lines of text, each with a style. Produced by
// ConsoleView, drawn by CursesScreen, read by tests as plain text.
#pragma once

#include <string>
#include <vector>

namespace rpc::operator_console {

enum class Style { kNormal, kTitle, kGood, kWarn, kAlert, kDim };

struct FrameLine {
  std::string text;
  Style style = Style::kNormal;
};

struct Frame {
  std::vector<FrameLine> lines;

  void add(std::string text, Style style = Style::kNormal) {
    lines.push_back({std::move(text), style});
  }
  /// All lines joined with '\n'.
  std::string text() const {
    std::string out;
    for (const auto& l : lines) out += l.text + "\n";
    return out;
  }
};

}  // namespace rpc::operator_console
