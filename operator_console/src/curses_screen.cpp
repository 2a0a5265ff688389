#include "rpc/operator_console/curses_screen.hpp"

#include <curses.h>

#include <stdexcept>

#include "rpc/operator_console/key_input.hpp"

namespace rpc::operator_console {
namespace {

// Colour pairs by Style.
constexpr short kPairTitle = 1, kPairGood = 2, kPairWarn = 3, kPairAlert = 4;

attr_t style_attr(Style s, bool colors) {
  switch (s) {
    case Style::kTitle:
      return A_BOLD | (colors ? COLOR_PAIR(kPairTitle) : 0);
    case Style::kGood:
      return colors ? COLOR_PAIR(kPairGood) : A_NORMAL;
    case Style::kWarn:
      return A_BOLD | (colors ? COLOR_PAIR(kPairWarn) : 0);
    case Style::kAlert:
      return A_BOLD | A_REVERSE | (colors ? COLOR_PAIR(kPairAlert) : 0);
    case Style::kDim:
      return A_DIM;
    case Style::kNormal:
      break;
  }
  return A_NORMAL;
}

}  // namespace

CursesScreen::CursesScreen() {
  if (initscr() == nullptr)
    throw std::runtime_error("ncurses: cannot initialise the terminal (is TERM set?)");
  cbreak();
  noecho();
  keypad(stdscr, TRUE);
  nodelay(stdscr, TRUE);
  set_escdelay(25);
  curs_set(0);
  if (has_colors()) {
    start_color();
    use_default_colors();
    init_pair(kPairTitle, COLOR_CYAN, -1);
    init_pair(kPairGood, COLOR_GREEN, -1);
    init_pair(kPairWarn, COLOR_YELLOW, -1);
    init_pair(kPairAlert, COLOR_RED, -1);
    colors_ = true;
  }
}

CursesScreen::~CursesScreen() { endwin(); }

int CursesScreen::read_key() {
  int k = getch();
  while (k == KEY_RESIZE) k = getch();  // the next draw() uses the new size
  if (k == ERR) return -1;
  if (k == KEY_ENTER) return KeyInput::kEnter;
  if (k == KEY_BACKSPACE) return KeyInput::kBackspace;
  return k;
}

void CursesScreen::draw(const Frame& frame) {
  erase();
  const int h = rows(), w = cols();
  for (int i = 0; i < h && i < static_cast<int>(frame.lines.size()); ++i) {
    const auto& l = frame.lines[static_cast<std::size_t>(i)];
    const attr_t a = style_attr(l.style, colors_);
    attron(a);
    mvaddnstr(i, 0, l.text.c_str(), w);
    attroff(a);
  }
  refresh();
}

int CursesScreen::rows() const { return getmaxy(stdscr); }
int CursesScreen::cols() const { return getmaxx(stdscr); }

}  // namespace rpc::operator_console
