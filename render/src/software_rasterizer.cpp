#include <stb_image_write.h>  // implementation in Debian's libstb

#include <algorithm>
#include <cmath>
#include <gaittrust/render/software_rasterizer.hpp>

namespace gaittrust::render {

namespace {

struct Tex {
  const unsigned char* rgba;
  int w, h;
  void sample(float u, float v, float out[4]) const {
    // Bilinear: the font atlas is drawn at 1:1, but anti-aliased fringes sit between texels.
    const float x = std::clamp(u * w - 0.5f, 0.0f, static_cast<float>(w - 1));
    const float y = std::clamp(v * h - 0.5f, 0.0f, static_cast<float>(h - 1));
    const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
    const int x1 = std::min(x0 + 1, w - 1), y1 = std::min(y0 + 1, h - 1);
    const float fx = x - x0, fy = y - y0;
    for (int c = 0; c < 4; ++c) {
      auto at = [&](int xx, int yy) { return rgba[(yy * w + xx) * 4 + c] / 255.0f; };
      out[c] = (at(x0, y0) * (1 - fx) + at(x1, y0) * fx) * (1 - fy) +
               (at(x0, y1) * (1 - fx) + at(x1, y1) * fx) * fy;
    }
  }
};

void draw_triangle(const ImDrawVert& a, const ImDrawVert& b, const ImDrawVert& c,
                   const ImVec4& clip, const Tex& tex, RgbaImage& img) {
  const float area =
      (b.pos.x - a.pos.x) * (c.pos.y - a.pos.y) - (b.pos.y - a.pos.y) * (c.pos.x - a.pos.x);
  if (std::fabs(area) < 1e-12f) {
    return;
  }
  const int x0 =
      std::max(static_cast<int>(std::floor(std::min({a.pos.x, b.pos.x, c.pos.x, clip.z}))),
               std::max(0, static_cast<int>(clip.x)));
  const int x1 = std::min(static_cast<int>(std::ceil(std::max({a.pos.x, b.pos.x, c.pos.x}))),
                          std::min(img.width, static_cast<int>(std::ceil(clip.z))));
  const int y0 = std::max(static_cast<int>(std::floor(std::min({a.pos.y, b.pos.y, c.pos.y}))),
                          std::max(0, static_cast<int>(clip.y)));
  const int y1 = std::min(static_cast<int>(std::ceil(std::max({a.pos.y, b.pos.y, c.pos.y}))),
                          std::min(img.height, static_cast<int>(std::ceil(clip.w))));
  auto col = [](ImU32 v, int shift) { return ((v >> shift) & 0xFF) / 255.0f; };
  const float ca[4] = {col(a.col, IM_COL32_R_SHIFT), col(a.col, IM_COL32_G_SHIFT),
                       col(a.col, IM_COL32_B_SHIFT), col(a.col, IM_COL32_A_SHIFT)};
  const float cb[4] = {col(b.col, IM_COL32_R_SHIFT), col(b.col, IM_COL32_G_SHIFT),
                       col(b.col, IM_COL32_B_SHIFT), col(b.col, IM_COL32_A_SHIFT)};
  const float cc[4] = {col(c.col, IM_COL32_R_SHIFT), col(c.col, IM_COL32_G_SHIFT),
                       col(c.col, IM_COL32_B_SHIFT), col(c.col, IM_COL32_A_SHIFT)};
  const float inv = 1.0f / area;
  for (int y = y0; y < y1; ++y) {
    const float py = y + 0.5f;
    for (int x = x0; x < x1; ++x) {
      const float px = x + 0.5f;
      // Barycentric weights; a pixel centre on an edge belongs to the triangle (no gaps).
      const float w0 = ((b.pos.x - px) * (c.pos.y - py) - (b.pos.y - py) * (c.pos.x - px)) * inv;
      const float w1 = ((c.pos.x - px) * (a.pos.y - py) - (c.pos.y - py) * (a.pos.x - px)) * inv;
      const float w2 = 1.0f - w0 - w1;
      if (w0 < 0 || w1 < 0 || w2 < 0) {
        continue;
      }
      float t[4];
      tex.sample(w0 * a.uv.x + w1 * b.uv.x + w2 * c.uv.x, w0 * a.uv.y + w1 * b.uv.y + w2 * c.uv.y,
                 t);
      float s[4];
      for (int k = 0; k < 4; ++k) {
        s[k] = (w0 * ca[k] + w1 * cb[k] + w2 * cc[k]) * t[k];
      }
      std::uint8_t* d = &img.pixels[(static_cast<std::size_t>(y) * img.width + x) * 4];
      const float alpha = s[3];
      for (int k = 0; k < 3; ++k) {
        d[k] = static_cast<std::uint8_t>(
            std::lround(std::clamp(s[k] * alpha * 255.0f + d[k] * (1 - alpha), 0.0f, 255.0f)));
      }
      d[3] = 255;
    }
  }
}

void append_png(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<unsigned char>*>(context);
  const auto* bytes = static_cast<const unsigned char*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

void rasterize(const ImDrawData& data, const unsigned char* font_rgba, int font_w, int font_h,
               ImVec4 clear, RgbaImage& out) {
  out.width = static_cast<int>(data.DisplaySize.x);
  out.height = static_cast<int>(data.DisplaySize.y);
  out.pixels.assign(static_cast<std::size_t>(out.width) * out.height * 4, 0);
  for (std::size_t i = 0; i < out.pixels.size(); i += 4) {
    out.pixels[i] = static_cast<std::uint8_t>(clear.x * 255);
    out.pixels[i + 1] = static_cast<std::uint8_t>(clear.y * 255);
    out.pixels[i + 2] = static_cast<std::uint8_t>(clear.z * 255);
    out.pixels[i + 3] = 255;
  }
  const Tex tex{font_rgba, font_w, font_h};
  for (int l = 0; l < data.CmdListsCount; ++l) {
    const ImDrawList* list = data.CmdLists[l];
    for (const ImDrawCmd& cmd : list->CmdBuffer) {
      if (cmd.UserCallback) {
        continue;
      }
      const ImVec4 clip(cmd.ClipRect.x - data.DisplayPos.x, cmd.ClipRect.y - data.DisplayPos.y,
                        cmd.ClipRect.z - data.DisplayPos.x, cmd.ClipRect.w - data.DisplayPos.y);
      for (unsigned e = 0; e + 2 < cmd.ElemCount; e += 3) {
        const ImDrawIdx* idx = list->IdxBuffer.Data + cmd.IdxOffset + e;
        const ImDrawVert* v = list->VtxBuffer.Data + cmd.VtxOffset;
        draw_triangle(v[idx[0]], v[idx[1]], v[idx[2]], clip, tex, out);
      }
    }
  }
}

std::vector<unsigned char> encode_png(const RgbaImage& image) {
  std::vector<unsigned char> png;
  stbi_write_png_to_func(append_png, &png, image.width, image.height, 4, image.pixels.data(),
                         image.width * 4);
  return png;
}

}  // namespace gaittrust::render
