#include <gaittrust/render/opaque_fill.hpp>

namespace gaittrust::render {

namespace {

ImGuiContext* g_context = nullptr;
OpaqueFillHook g_hook = nullptr;

}  // namespace

void set_opaque_fill_hook(ImGuiContext* context, OpaqueFillHook hook) {
  g_context = hook ? context : nullptr;
  g_hook = hook;
}

void fill_opaque(ImDrawList* list, ImVec2 min, ImVec2 max, ImU32 color) {
  color |= IM_COL32_A_MASK;
  if (g_hook && g_context == ImGui::GetCurrentContext()) {
    g_hook(list, min, max, color);
  } else {
    list->AddRectFilled(min, max, color);
  }
}

ImU32 blend_over(ImU32 top, ImU32 below) {
  const unsigned a = (top >> IM_COL32_A_SHIFT) & 0xFF;
  auto mix = [&](int shift) {
    const unsigned t = (top >> shift) & 0xFF, b = (below >> shift) & 0xFF;
    return ((t * a + b * (255 - a) + 127) / 255) << shift;
  };
  return mix(IM_COL32_R_SHIFT) | mix(IM_COL32_G_SHIFT) | mix(IM_COL32_B_SHIFT) | IM_COL32_A_MASK;
}

}  // namespace gaittrust::render
