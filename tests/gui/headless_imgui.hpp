#pragma once
// A headless ImGui context for the workbench tests: 1280x800, fonts built, no window, no GL;
// current while it lives (the one before is current again after it).
#include <imgui.h>

#include "gui/workbench.hpp"

namespace gaittrust::headless {

class HeadlessImGui {
 public:
  HeadlessImGui() : previous_(ImGui::GetCurrentContext()), ctx_(ImGui::CreateContext()) {
    ImGui::SetCurrentContext(ctx_);
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(1280, 800);
    io.DeltaTime = 1.0f / 60.0f;
    unsigned char* px = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&px, &w, &h);
  }
  ~HeadlessImGui() {
    ImGui::DestroyContext(ctx_);
    ImGui::SetCurrentContext(previous_);
  }
  HeadlessImGui(const HeadlessImGui&) = delete;
  HeadlessImGui& operator=(const HeadlessImGui&) = delete;
  // One workbench frame at time t.
  void frame(gui::Workbench& wb, double t) {
    ImGui::NewFrame();
    wb.frame(t, 1.0 / 60.0);
    ImGui::Render();
  }

 private:
  ImGuiContext* previous_;
  ImGuiContext* ctx_;
};

}  // namespace gaittrust::headless
