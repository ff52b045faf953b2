#pragma once
// The last key and focus events as the window received them from GLFW and as they were fed to
// ImGui's backend, with the frame and the time of each: the probe shows them, so a test that
// finds a key tap lost can tell where it went (never received, fed without Ctrl, or fed and not
// acted on).
#include <deque>
#include <string>

#include "gui/key_event_queue.hpp"

namespace gaittrust::gui {

class KeyEventLog {
 public:
  static constexpr std::size_t kKept = 24;

  // `frame`: frames begun so far; `time_s`: the window's clock.
  void received(const KeyEvent& e, long frame, double time_s);
  // `ctrl`: ImGui's io.KeyCtrl after the backend took the event.
  void fed(const KeyEvent& e, long frame, double time_s, bool ctrl);
  void focus(bool focused, long frame, double time_s);
  // "key_event FRAME TIME_S received|fed|focus ..." lines, oldest first, each ending in '\n'.
  std::string text() const;

 private:
  void add(std::string line);
  std::deque<std::string> lines_;
};

}  // namespace gaittrust::gui
