#pragma once
// The keys the shortcuts name that ImGui 1.86 does not (ImGuiKey_ has Z, Y, Space, the arrows,
// Home, End, ...). Their index in ImGui's io.KeysDown is the window backend's own key code, so it
// is asked of the platform layer (glfw_key_codes.cpp), never written in the panels.
namespace gaittrust::gui::platform {

enum class Key { o, s, e, q, f1 };

int key_index(Key key);

}  // namespace gaittrust::gui::platform
