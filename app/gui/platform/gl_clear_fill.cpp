#include "gui/platform/gl_clear_fill.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <gaittrust/render/opaque_fill.hpp>

namespace gaittrust::gui::platform {

namespace {

struct Fill {
  ImVec2 min, max;
  ImU32 color;
};
std::deque<Fill> g_fills;  // stable addresses until the frame is rendered
ImVec2 g_display_pos, g_scale(1, 1);
int g_fb_height = 0;

void clear_rect(const ImDrawList*, const ImDrawCmd* cmd) {
  const Fill& f = *static_cast<const Fill*>(cmd->UserCallbackData);
  // Inside the command's clip rectangle, as the triangles would have been.
  const float x0 = std::max(f.min.x, cmd->ClipRect.x), y0 = std::max(f.min.y, cmd->ClipRect.y);
  const float x1 = std::min(f.max.x, cmd->ClipRect.z), y1 = std::min(f.max.y, cmd->ClipRect.w);
  if (x1 <= x0 || y1 <= y0) {
    return;
  }
  // Pixel centres inside the rectangle, as the rasteriser fills a triangle's.
  const int px0 = static_cast<int>(std::lround((x0 - g_display_pos.x) * g_scale.x));
  const int px1 = static_cast<int>(std::lround((x1 - g_display_pos.x) * g_scale.x));
  const int py0 = static_cast<int>(std::lround((y0 - g_display_pos.y) * g_scale.y));
  const int py1 = static_cast<int>(std::lround((y1 - g_display_pos.y) * g_scale.y));
  if (px1 <= px0 || py1 <= py0) {
    return;
  }
  glScissor(px0, g_fb_height - py1, px1 - px0, py1 - py0);
  const ImVec4 c = ImGui::ColorConvertU32ToFloat4(f.color);
  glClearColor(c.x, c.y, c.z, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

void add_fill(ImDrawList* list, ImVec2 min, ImVec2 max, ImU32 color) {
  g_fills.push_back({min, max, color});
  list->AddCallback(clear_rect, &g_fills.back());
}

}  // namespace

void install_gl_clear_fill() {
  render::set_opaque_fill_hook(ImGui::GetCurrentContext(), add_fill);
}

void gl_clear_fill_before_render(const ImDrawData& data, int framebuffer_height) {
  g_display_pos = data.DisplayPos;
  g_scale = data.FramebufferScale;
  g_fb_height = framebuffer_height;
}

void gl_clear_fill_after_render() {
  g_fills.clear();
}

}  // namespace gaittrust::gui::platform
