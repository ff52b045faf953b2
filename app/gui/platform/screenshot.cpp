#include "gui/platform/screenshot.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <gaittrust/render/software_rasterizer.hpp>

#include "cli/common.hpp"

namespace gaittrust::gui::platform {

void write_framebuffer_png(const std::string& path, int width, int height) {
  render::RgbaImage image;
  image.width = width;
  image.height = height;
  image.pixels.resize(static_cast<std::size_t>(width) * height * 4);
  std::vector<unsigned char> rows(image.pixels.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  // OpenGL's first row is the bottom one.
  const std::size_t stride = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height; ++y) {
    std::copy_n(rows.data() + (height - 1 - y) * stride, stride, image.pixels.data() + y * stride);
  }
  for (std::size_t i = 3; i < image.pixels.size(); i += 4) {
    image.pixels[i] = 255;
  }
  cli::write_png_output(path, render::encode_png(image));  // "-": standard output
}

}  // namespace gaittrust::gui::platform
