#include "terminal_screen.hpp"

#include <curses.h>
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace lauv::console {

TerminalScreen::TerminalScreen() {
  // newterm, not initscr: initscr exits the process itself when the
  // terminal is unusable; newterm reports it.
  screen_ = newterm(nullptr, stdout, stdin);
  if (screen_ == nullptr) {
    const char* term = std::getenv("TERM");
    throw std::runtime_error(std::string("cannot use the terminal (TERM=") +
                             (term != nullptr ? term : "unset") + ")");
  }
  set_term(screen_);
  cbreak();
  noecho();
  keypad(stdscr, TRUE);
  curs_set(0);
}

TerminalScreen::~TerminalScreen() {
  endwin();
  delscreen(screen_);
}

void TerminalScreen::move_selection(const ViewSet& views, int step) {
  if (views.size() == 0)
    return;
  std::vector<std::string> names;
  for (const auto& [name, v] : views.vehicles())
    names.push_back(name);
  auto it = std::find(names.begin(), names.end(), selected_);
  long i = it == names.end() ? 0 : (it - names.begin()) + step;
  i = std::clamp<long>(i, 0, static_cast<long>(names.size()) - 1);
  selected_ = names[static_cast<std::size_t>(i)];
}

KeyAction TerminalScreen::handle_key(int timeout_ms, const ViewSet& views) {
  if (selected_.empty() || views.find(selected_) == nullptr)
    move_selection(views, 0);
  timeout(timeout_ms);
  const int c = getch();
  if (c == ERR) {
    // getch() says ERR both for "no key" and for a hung-up terminal.
    pollfd in{STDIN_FILENO, POLLIN, 0};
    if (poll(&in, 1, 0) > 0 && (in.revents & (POLLHUP | POLLERR | POLLNVAL)) != 0)
      return KeyAction::kTerminalGone;
    return KeyAction::kNone;
  }
  if (c == KEY_RESIZE)
    return KeyAction::kHandled;  // a resized window is not an answer to the prompt
  if (confirming_abort_) {
    confirming_abort_ = false;
    return c == 'y' || c == 'Y' ? KeyAction::kAbortConfirmed : KeyAction::kHandled;
  }
  switch (c) {
    case 'q':
    case 'Q':
      return KeyAction::kQuit;
    case KEY_UP:
    case 'k':
      move_selection(views, -1);
      break;
    case KEY_DOWN:
    case 'j':
      move_selection(views, +1);
      break;
    case 'a':
    case 'A':
      confirming_abort_ = !selected_.empty();
      break;
    default:
      break;
  }
  return KeyAction::kHandled;
}

void TerminalScreen::draw(const ViewSet& views, const AbortSender& aborts,
                          const std::string& heading, const std::vector<std::string>& log_lines,
                          Clock::time_point now, const StalePolicy& policy) {
  erase();
  const int rows = LINES, cols = COLS;
  int row = 0;
  auto put = [&](const std::string& text, int attr = A_NORMAL) {
    if (row >= rows)
      return;
    attron(attr);
    mvaddnstr(row++, 0, text.c_str(), cols);
    attroff(attr);
  };
  put(heading, A_BOLD);
  put("keys: up/down select   a abort the selected vehicle   q quit");
  ++row;
  put(views.size() == 0 ? "No vehicle seen yet (waiting for a bridge or a daemon on this domain)"
                        : "Vehicles:");
  for (const auto& [name, v] : views.vehicles())
    put((name == selected_ ? "> " : "  ") + list_row(v, now, policy),
        name == selected_ ? A_REVERSE : A_NORMAL);
  ++row;
  if (const VehicleView* v = views.find(selected_)) {
    put("Vehicle " + selected_ + ":", A_BOLD);
    for (const TextLine& l : detail_lines(*v, now, policy))
      put("  " + l.text, l.stale ? A_DIM : A_NORMAL);
    const AbortStatus a = aborts.status(selected_);
    if (a.state != AbortState::kNone)
      put("  Abort     " + std::string(abort_state_name(a.state)) +
              (a.state == AbortState::kSent ? "; " + abort_link_text(a, now) : std::string()) +
              (a.error.empty() ? "" : ": " + a.error),
          A_BOLD);
  }
  if (confirming_abort_) {
    ++row;
    put("ABORT " + selected_ +
            "? Thrust off, fins neutral until the daemon restarts. y: abort, "
            "any other key: cancel",
        A_BOLD | A_REVERSE);
  }
  if (!notice_.empty()) {
    ++row;
    put(notice_, A_BOLD | A_REVERSE);
  }
  row = std::max(row + 1, rows - static_cast<int>(log_lines.size()));
  for (std::string l : log_lines) {
    if (!l.empty() && l.back() == '\n')
      l.pop_back();
    put(l, A_DIM);
  }
  refresh();
}

}  // namespace lauv::console
