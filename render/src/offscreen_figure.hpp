#pragma once
// One headless ImGui frame in a window the size of the image, rasterised on the CPU: what the
// exported figures (curve, error, x/y) share. Its own ImGui context, so a figure can be drawn from
// inside the workbench's frame; the caller's context is back when this goes.
#include <imgui.h>

#include <gaittrust/render/software_rasterizer.hpp>

namespace gaittrust::render {

class OffscreenFigure {
 public:
  // large_meshes: draw lists of more than 2^16 vertices (trajectories of thousands of poses);
  // ImGui then starts new commands at a vertex offset, which the rasteriser honours.
  // style: its colours (a theme's) for the frame and the background behind it; null: ImGui's
  // dark style on the figures' own dark background.
  OffscreenFigure(int width, int height, const char* window_name, bool large_meshes = false,
                  const ImGuiStyle* style = nullptr);
  ~OffscreenFigure();
  OffscreenFigure(const OffscreenFigure&) = delete;
  OffscreenFigure& operator=(const OffscreenFigure&) = delete;
  // Ends the window and the frame and rasterises it on the figures' background.
  RgbaImage finish();

 private:
  ImGuiContext* previous_;
  ImGuiContext* ctx_;
  unsigned char* font_ = nullptr;
  int font_w_ = 0, font_h_ = 0;
  ImVec4 background_{0.09f, 0.09f, 0.11f, 1.0f};
};

}  // namespace gaittrust::render
