#pragma once
// The window's fast path for render::fill_opaque: each opaque rectangle becomes an ImGui draw
// callback that clears its pixels with a scissored glClear, in draw order (llvmpipe clears a
// rectangle for a fraction of the cost of the two blended, textured triangles ImGui would draw).
#include <imgui.h>

namespace gaittrust::gui::platform {

// Registers the hook for the current ImGui context.
void install_gl_clear_fill();
// Before ImGui_ImplOpenGL3_RenderDrawData: where the draw data lands in the framebuffer.
void gl_clear_fill_before_render(const ImDrawData& data, int framebuffer_height);
// After it: the frame's rectangles are no longer needed.
void gl_clear_fill_after_render();

}  // namespace gaittrust::gui::platform
