#include "gui/key_event_log.hpp"

#include <cstdio>

namespace gaittrust::gui {

namespace {

std::string key_event_line(const char* what, const KeyEvent& e, long frame, double time_s) {
  char buf[160];
  if (e.kind == KeyEvent::Kind::character) {
    std::snprintf(buf, sizeof buf, "key_event %ld %.3f %s char %u", frame, time_s, what,
                  e.character);
  } else {
    std::snprintf(buf, sizeof buf, "key_event %ld %.3f %s key %d scancode %d action %d mods %d",
                  frame, time_s, what, e.key, e.scancode, e.action, e.mods);
  }
  return buf;
}

}  // namespace

void KeyEventLog::received(const KeyEvent& e, long frame, double time_s) {
  add(key_event_line("received", e, frame, time_s));
}

void KeyEventLog::fed(const KeyEvent& e, long frame, double time_s, bool ctrl) {
  add(key_event_line("fed", e, frame, time_s) + (ctrl ? " ctrl 1" : " ctrl 0"));
}

void KeyEventLog::focus(bool focused, long frame, double time_s) {
  char buf[80];
  std::snprintf(buf, sizeof buf, "key_event %ld %.3f focus %d", frame, time_s, focused ? 1 : 0);
  add(buf);
}

std::string KeyEventLog::text() const {
  std::string out;
  for (const std::string& line : lines_) {
    out += line;
    out += '\n';
  }
  return out;
}

void KeyEventLog::add(std::string line) {
  lines_.push_back(std::move(line));
  if (lines_.size() > kKept) {
    lines_.pop_front();
  }
}

}  // namespace gaittrust::gui
