#pragma once
// Renders ImGui draw data into an RGBA8 image on the CPU: textured, vertex-coloured triangles with
// clipping and alpha blending, the same primitives ImGui's OpenGL backends draw. It lets
// `gaittrust render` write figures with no display and no OpenGL.
#include <imgui.h>

#include <cstdint>
#include <vector>

namespace gaittrust::render {

struct RgbaImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // row-major, top row first, 4 bytes a pixel
};

// `font_rgba` is the font atlas (io.Fonts->GetTexDataAsRGBA32), the only texture ImGui uses here.
void rasterize(const ImDrawData& data, const unsigned char* font_rgba, int font_w, int font_h,
               ImVec4 clear, RgbaImage& out);

// PNG bytes of an image (stb_image_write).
std::vector<unsigned char> encode_png(const RgbaImage& image);

}  // namespace gaittrust::render
