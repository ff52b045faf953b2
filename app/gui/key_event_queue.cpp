#include "gui/key_event_queue.hpp"

#include <algorithm>

namespace gaittrust::gui {

std::vector<KeyEvent> KeyEventQueue::take_frame() {
  std::vector<KeyEvent> frame;
  std::vector<int> changed;  // keys released or pressed in this frame
  bool pressed = false;      // the frame holds a press: it changes nothing after it
  while (!queue_.empty()) {
    const KeyEvent& e = queue_.front();
    const bool changes =
        e.kind == KeyEvent::Kind::key && (e.action == kPress || e.action == kRelease);
    if (changes) {
      // ImGui sees only the frame's end: a press must be seen with the keys held when it went
      // down (`xdotool key ctrl+z` releases Ctrl before Z; with Ctrl's press taken a frame
      // earlier, its release in Z's frame made the tap a plain Z), and a key changed twice would
      // not be seen to change.
      if (pressed || std::find(changed.begin(), changed.end(), e.key) != changed.end()) {
        break;  // waits for the next frame
      }
      changed.push_back(e.key);
      pressed = e.action == kPress;
    }
    frame.push_back(e);
    queue_.pop_front();
  }
  return frame;
}

}  // namespace gaittrust::gui
