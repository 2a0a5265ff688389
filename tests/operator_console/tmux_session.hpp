// A detached tmux session on a private server socket, for driving a terminal
// program in tests: start, send keys, capture the pane; the destructor kills
// that server (only it) and removes its socket file.
#pragma once

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

namespace rpc::test {

class TmuxSession {
 public:
  /// Starts `command` (a shell command line) in a `cols` x `rows` pane.
  TmuxSession(const std::string& socket, const std::string& command, int cols = 120, int rows = 40)
      : socket_("/tmp/" + socket + "_" + std::to_string(::getpid()) + "_" +
                std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()) +
                ".tmux") {
    // remain-on-exit keeps the pane (and its last screen) when the program dies.
    ok_ = run("new-session -d -s main -x " + std::to_string(cols) + " -y " + std::to_string(rows) +
              " " + quote(command)) == 0;
    if (ok_) run("set-option -t main remain-on-exit on");
  }
  ~TmuxSession() {
    run("kill-server");
    std::remove(socket_.c_str());
  }
  TmuxSession(const TmuxSession&) = delete;
  TmuxSession& operator=(const TmuxSession&) = delete;

  bool ok() const { return ok_; }

  /// Literal text (no key-name lookup). `target`: a pane, e.g. "main.1" (default: the active one).
  void type(const std::string& text, const std::string& target = "main") {
    run("send-keys -t " + target + " -l " + quote(text));
  }
  /// tmux key names: Enter, Space, Escape, BSpace, C-e ...
  void key(const std::string& name, const std::string& target = "main") { run("send-keys -t " + target + " " + name); }
  /// Number of panes of the session's window.
  int panes() const {
    FILE* p = ::popen(("tmux -S " + socket_ + " list-panes -t main 2>/dev/null | wc -l").c_str(), "r");
    if (p == nullptr) return 0;
    int n = 0;
    if (std::fscanf(p, "%d", &n) != 1) n = 0;
    ::pclose(p);
    return n;
  }

  std::string capture(const std::string& target = "main") const {
    const std::string cmd = "tmux -S " + socket_ + " capture-pane -p -t " + target + " 2>/dev/null";
    std::string out;
    FILE* p = ::popen(cmd.c_str(), "r");
    if (p == nullptr) return out;
    char buf[4096];
    size_t n = 0;
    while ((n = std::fread(buf, 1, sizeof(buf), p)) > 0) out.append(buf, n);
    ::pclose(p);
    return out;
  }

  /// "<pane_dead> <pane_dead_status> sig<pane_dead_signal>", e.g. "1 0 sig" once
  /// the program exited 0; "1  sig" while tmux has not reaped it yet.
  std::string pane_state(const std::string& target = "main.0") const {
    const std::string cmd =
        "tmux -S " + socket_ + " display-message -p -t " + target +
        " '#{pane_dead} #{pane_dead_status} sig#{pane_dead_signal}'";
    std::string out;
    FILE* p = ::popen(cmd.c_str(), "r");
    if (p == nullptr) return out;
    char buf[256];
    size_t n = 0;
    while ((n = std::fread(buf, 1, sizeof(buf), p)) > 0) out.append(buf, n);
    ::pclose(p);
    while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
    return out;
  }

  /// Polls the pane until it contains `text` (true) or `timeout_s` passes.
  bool wait_for_text(const std::string& text, double timeout_s, const std::string& target = "main") const {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < end) {
      if (capture(target).find(text) != std::string::npos) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
  }

  static std::string quote(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
  }

 private:
  int run(const std::string& args) const {
    return std::system(("tmux -S " + socket_ + " " + args + " >/dev/null 2>&1").c_str());
  }

  std::string socket_;
  bool ok_ = false;
};

}  // namespace rpc::test
