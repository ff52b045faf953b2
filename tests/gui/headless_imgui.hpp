#pragma once
// A headless ImGui context for the workbench tests: fonts built, no window, no GL.
#include <imgui.h>

#include "gui/workbench.hpp"

namespace gaittrust::test_support {

struct HeadlessImGui {
  HeadlessImGui() {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(1280, 800);
    io.DeltaTime = 1.0f / 60.0f;
    unsigned char* px = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&px, &w, &h);
  }
  ~HeadlessImGui() { ImGui::DestroyContext(); }
  HeadlessImGui(const HeadlessImGui&) = delete;
  HeadlessImGui& operator=(const HeadlessImGui&) = delete;
  void frame(gui::Workbench& wb, double t) {
    ImGui::NewFrame();
    wb.frame(t, 1.0 / 60.0);
    ImGui::Render();
  }
};

}  // namespace gaittrust::test_support
