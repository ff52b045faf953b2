#pragma once
// Reads the current OpenGL framebuffer and writes it as a PNG (atomically).
#include <string>

namespace gaittrust::gui::platform {

void write_framebuffer_png(const std::string& path, int width, int height);

}  // namespace gaittrust::gui::platform
