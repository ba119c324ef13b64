// The interactive screen (ncurses): the vehicle list, the selected vehicle's
// panel, its abort status and the newest log lines, redrawn in place. Keys:
// up/down (or k/j) select, a then y aborts the selected vehicle, q quits.
// The terminal is restored when the screen is destroyed.
#pragma once

#include <string>
#include <vector>

#include "abort_sender.hpp"
#include "view_text.hpp"

struct screen;  // ncurses' SCREEN; curses.h (and its macros) stay in the .cpp

namespace lauv::console {

// kHandled: a key changed the screen (selection, prompt): redraw now.
// kTerminalGone: the terminal hung up (its window closed without a SIGHUP
// reaching us): nothing can be shown or typed any more.
enum class KeyAction { kNone, kHandled, kQuit, kAbortConfirmed, kTerminalGone };

class TerminalScreen {
 public:
  /// Takes over the terminal (stdin, stdout, $TERM). Throws
  /// std::runtime_error if it cannot (e.g. an unknown TERM).
  TerminalScreen();
  ~TerminalScreen();
  TerminalScreen(const TerminalScreen&) = delete;
  TerminalScreen& operator=(const TerminalScreen&) = delete;

  /// Waits up to `timeout_ms` for a key and handles it (selection, the abort
  /// prompt); returns what the caller must do.
  KeyAction handle_key(int timeout_ms, const ViewSet& views);
  /// The selected vehicle's name ("" while there is none).
  const std::string& selected() const noexcept { return selected_; }
  /// A line drawn above the log until replaced ("" clears it).
  void set_notice(std::string text) { notice_ = std::move(text); }
  void draw(const ViewSet& views, const AbortSender& aborts, const std::string& heading,
            const std::vector<std::string>& log_lines, Clock::time_point now,
            const StalePolicy& policy);

 private:
  void move_selection(const ViewSet& views, int step);
  ::screen* screen_ = nullptr;
  std::string selected_;
  std::string notice_;
  bool confirming_abort_ = false;
};

}  // namespace lauv::console
