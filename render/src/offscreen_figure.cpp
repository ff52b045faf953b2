#include "offscreen_figure.hpp"

#include <algorithm>
#include <gaittrust/render/figure.hpp>
#include <iterator>

namespace gaittrust::render {

OffscreenFigure::OffscreenFigure(int width, int height, const char* window_name, bool large_meshes,
                                 const ImGuiStyle* style)
    : previous_(ImGui::GetCurrentContext()), ctx_(ImGui::CreateContext()) {
  ImGui::SetCurrentContext(ctx_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DeltaTime = 1.0f / 60.0f;
  if (large_meshes) {
    io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;
  }
  load_ui_font(io, 17.0f);
  io.Fonts->GetTexDataAsRGBA32(&font_, &font_w_, &font_h_);
  ImGui::StyleColorsDark();
  if (style) {
    // The colours only: sizes stay the figure's (its font is its own, not the UI scale's).
    std::copy(std::begin(style->Colors), std::end(style->Colors), ImGui::GetStyle().Colors);
    const ImVec4 bg = style->Colors[ImGuiCol_WindowBg];
    background_ = ImVec4(bg.x, bg.y, bg.z, 1.0f);
  }
  ImGui::GetStyle().AntiAliasedLinesUseTex = false;  // the rasteriser samples only glyphs

  ImGui::NewFrame();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(io.DisplaySize);
  ImGui::Begin(
      window_name, nullptr,
      ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
}

OffscreenFigure::~OffscreenFigure() {
  ImGui::DestroyContext(ctx_);
  ImGui::SetCurrentContext(previous_);
}

RgbaImage OffscreenFigure::finish() {
  ImGui::End();
  ImGui::Render();
  RgbaImage image;
  rasterize(*ImGui::GetDrawData(), font_, font_w_, font_h_, background_, image);
  return image;
}

}  // namespace gaittrust::render
