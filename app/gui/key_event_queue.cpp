#include "gui/key_event_queue.hpp"

#include <algorithm>

namespace gaittrust::gui {

std::vector<KeyEvent> KeyEventQueue::take_frame() {
  std::vector<KeyEvent> frame;
  std::vector<int> changed;  // keys pressed or released in this frame
  while (!queue_.empty()) {
    const KeyEvent& e = queue_.front();
    const bool changes =
        e.kind == KeyEvent::Kind::key && (e.action == kPress || e.action == kRelease);
    if (changes) {
      if (std::find(changed.begin(), changed.end(), e.key) != changed.end()) {
        break;  // its second change waits for the next frame
      }
      changed.push_back(e.key);
    }
    frame.push_back(e);
    queue_.pop_front();
  }
  return frame;
}

}  // namespace gaittrust::gui
