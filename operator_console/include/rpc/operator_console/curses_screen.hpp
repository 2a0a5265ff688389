// RAII owner of the terminal through ncurses.
//
// ncurses is process-global state (stdscr, terminal modes): construct exactly
// one CursesScreen per process. The constructor initialises the screen
// (cbreak so Ctrl-C still raises SIGINT, no echo, keypad, non-blocking reads,
// hidden cursor, colours when the terminal has them); the destructor restores
// the terminal (endwin), also when leaving by an exception.
#pragma once

#include "rpc/operator_console/frame.hpp"

namespace rpc::operator_console {

class CursesScreen {
 public:
  CursesScreen();
  ~CursesScreen();
  CursesScreen(const CursesScreen&) = delete;
  CursesScreen& operator=(const CursesScreen&) = delete;

  /// Next key without blocking, -1 when none. Enter → '\n', Backspace → 127
  /// (KeyInput's codes); terminal resizes are absorbed (the next draw uses
  /// the new size); other special keys are returned as ncurses codes.
  int read_key();
  /// Replaces the screen content with `frame` (cut to the window size).
  void draw(const Frame& frame);
  int rows() const;
  int cols() const;

 private:
  bool colors_ = false;
};

}  // namespace rpc::operator_console
