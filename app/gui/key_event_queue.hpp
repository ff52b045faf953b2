#pragma once
// Key and character events held between the window's callbacks and ImGui, handed over one frame
// at a time. ImGui 1.86 reads a key's state once a frame (io.KeysDown), so a press and a release
// that arrive in one poll (a quick tap, `xdotool key`) would never be seen, and a chord's key
// pressed in the frame that releases its modifier would be seen without it. Here a frame takes
// events in order until one would change a key that already changed in that frame or would follow
// a press (releases, then at most one press, each frame), and the rest wait for the next frame:
// ImGui sees every press with exactly the keys held when it went down. No GLFW here: the codes
// are passed through as the window gave them.
#include <deque>
#include <vector>

namespace gaittrust::gui {

struct KeyEvent {
  enum class Kind { key, character } kind = Kind::key;
  int key = 0, scancode = 0, action = 0, mods = 0;  // kind key (GLFW's codes; action 0 release)
  unsigned int character = 0;                       // kind character
};

class KeyEventQueue {
 public:
  static constexpr int kRelease = 0, kPress = 1;  // GLFW_RELEASE, GLFW_PRESS (else: repeat)

  void push(const KeyEvent& e) { queue_.push_back(e); }
  bool empty() const { return queue_.empty(); }
  // The events of the next frame, in order: releases of distinct keys, then at most one press
  // (repeats and characters go along with the changes they follow).
  std::vector<KeyEvent> take_frame();

 private:
  std::deque<KeyEvent> queue_;
};

}  // namespace gaittrust::gui
