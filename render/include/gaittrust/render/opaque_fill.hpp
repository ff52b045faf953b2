#pragma once
// Opaque rectangles (a view's background) that the window's renderer may fill faster than a
// triangle: on llvmpipe (software OpenGL) every ImGui triangle runs a textured, blended fragment
// shader, while a scissored clear of the same pixels costs a fraction of it. The window
// registers a hook for its ImGui context (app/gui/gl_clear_fill.cpp); without one (figures
// rasterised in software, headless tests) the rectangle is an ordinary AddRectFilled. The pixels
// are the same either way.
#include <imgui.h>

namespace gaittrust::render {

using OpaqueFillHook = void (*)(ImDrawList* list, ImVec2 min, ImVec2 max, ImU32 color);

// Registers `hook` for `context` (nullptr removes it).
void set_opaque_fill_hook(ImGuiContext* context, OpaqueFillHook hook);

// Fills [min, max] with `color`, drawn with full alpha, in the list's order.
void fill_opaque(ImDrawList* list, ImVec2 min, ImVec2 max, ImU32 color);

// `top` with its alpha drawn over the opaque `below`: the one opaque colour the two give.
ImU32 blend_over(ImU32 top, ImU32 below);

}  // namespace gaittrust::render
