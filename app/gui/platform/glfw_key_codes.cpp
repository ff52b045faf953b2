// GLFW's key codes, as ImGui's GLFW backend indexes io.KeysDown by them (only the header's
// constants: nothing here calls GLFW, so the workbench library needs no window to link).
#include <GLFW/glfw3.h>

#include "gui/platform/key_codes.hpp"

namespace gaittrust::gui::platform {

int key_index(Key key) {
  switch (key) {
    case Key::o:
      return GLFW_KEY_O;
    case Key::s:
      return GLFW_KEY_S;
    case Key::e:
      return GLFW_KEY_E;
    case Key::q:
      return GLFW_KEY_Q;
    case Key::f1:
      return GLFW_KEY_F1;
  }
  return -1;
}

}  // namespace gaittrust::gui::platform
