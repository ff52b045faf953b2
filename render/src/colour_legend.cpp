#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gaittrust/render/colormap.hpp>
#include <gaittrust/render/colour_legend.hpp>

namespace gaittrust::render {

ImU32 legend_color(const ColourLegend& legend, double value) {
  switch (legend.map) {
    case LegendMap::phase:
      return cyclic_color(value);
    case LegendMap::trust:
      return trust_color(value);
    case LegendMap::error:
      return viridis(legend.hi > legend.lo ? (value - legend.lo) / (legend.hi - legend.lo) : 0.0);
  }
  return IM_COL32(128, 128, 128, 255);
}

LegendTicks legend_ticks(double lo, double hi, std::size_t max_ticks) {
  LegendTicks t;
  max_ticks = std::clamp<std::size_t>(max_ticks, 2, t.ticks.size());
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) {
    t.ticks[0].value = lo;
    std::snprintf(t.ticks[0].label, sizeof t.ticks[0].label, "%.3g", lo);
    t.count = 1;
    return t;
  }
  // The smallest round spacing that keeps the count within max_ticks.
  const double raw = (hi - lo) / static_cast<double>(max_ticks - 1);
  const int p = static_cast<int>(std::floor(std::log10(raw)));
  double step = 0.0;
  for (int q = p; q <= p + 1 && step == 0.0; ++q) {
    const double pw = q >= 0 ? std::pow(10.0, q) : 1.0 / std::pow(10.0, -q);
    for (int m : {1, 2, 5}) {
      if (m * pw >= raw * (1.0 - 1e-9)) {
        step = m * pw;
        break;
      }
    }
  }
  // Decimals: as many as the spacing has (0.25 two, 0.5 one, 2 none).
  int decimals = 0;
  while (decimals < 9) {
    const double scaled = step * std::pow(10.0, decimals);
    if (std::abs(scaled - std::round(scaled)) < 1e-6 * scaled) {
      break;
    }
    ++decimals;
  }
  const double eps = 1e-9 * step;
  const auto k0 = static_cast<long>(std::ceil((lo - eps) / step));
  const auto k1 = static_cast<long>(std::floor((hi + eps) / step));
  for (long k = k0; k <= k1 && t.count < max_ticks; ++k) {
    LegendTick& tick = t.ticks[t.count++];
    tick.value = k == 0 ? 0.0 : static_cast<double>(k) * step;
    std::snprintf(tick.label, sizeof tick.label, "%.*f", decimals, tick.value);
  }
  return t;
}

void format_data_range(double lo, double hi, const char* unit, char* out, std::size_t size) {
  std::snprintf(out, size, "%.3g .. %.3g%s%s", lo, hi, unit && *unit ? " " : "", unit ? unit : "");
}

void draw_colour_legend(ImDrawList* dl, const ColourLegend& legend, ImVec2 min, ImVec2 max) {
  const float font = ImGui::GetFontSize();
  const float pad = 0.4f * font, gap = 0.3f * font, tick_len = 0.25f * font;
  const float bar_w = 0.7f * font;
  const float bar_h = std::clamp(0.3f * (max.y - min.y), 4.0f * font, 8.0f * font);
  const LegendTicks ticks = legend_ticks(legend.lo, legend.hi, 5);
  float label_w = 0.0f;
  for (std::size_t i = 0; i < ticks.count; ++i) {
    label_w = std::max(label_w, ImGui::CalcTextSize(ticks.ticks[i].label).x);
  }
  char range[48] = {};
  if (legend.data_range) {
    const char* unit = legend.map == LegendMap::error ? "m" : "";
    format_data_range(legend.data_min, legend.data_max, unit, range, sizeof range);
  }
  const float title_w = ImGui::CalcTextSize(legend.title).x;
  const float range_w = legend.data_range ? ImGui::CalcTextSize(range).x : 0.0f;
  const float inner_w = std::max({title_w, label_w + gap + tick_len + bar_w, range_w});
  const float line_h = font + 0.2f * font;
  const float box_h =
      pad + line_h + 0.5f * font + bar_h + 0.5f * font + (legend.data_range ? line_h : 0.0f) + pad;
  const ImVec2 b1(max.x - 0.6f * font, min.y + 0.6f * font);
  const ImVec2 b0(b1.x - inner_w - 2.0f * pad, b1.y);
  const ImVec2 b2(b1.x, b1.y + box_h);
  dl->AddRectFilled(b0, b2, IM_COL32(18, 20, 24, 190));
  const ImU32 text = IM_COL32(220, 220, 225, 255);
  dl->AddText(ImVec2(b1.x - pad - title_w, b0.y + pad), text, legend.title);

  // The bar, top = hi: linear pieces, as many as the map needs to be drawn exactly (viridis is
  // linear between its 9 samples, trust is linear) or closely (the cyclic cosines).
  const int pieces = legend.map == LegendMap::phase ? 16 : legend.map == LegendMap::error ? 8 : 1;
  const float x1 = b1.x - pad, x0 = x1 - bar_w;
  const float y_top = b0.y + pad + line_h + 0.5f * font, y_bottom = y_top + bar_h;
  const double span = legend.hi - legend.lo;
  for (int k = 0; k < pieces; ++k) {
    const double f0 = static_cast<double>(k) / pieces, f1 = static_cast<double>(k + 1) / pieces;
    const ImU32 c_lo = legend_color(legend, legend.lo + f0 * span);
    const ImU32 c_hi = legend_color(legend, legend.lo + f1 * span);
    const float ya = y_bottom - static_cast<float>(f1) * bar_h;
    const float yb = y_bottom - static_cast<float>(f0) * bar_h;
    dl->AddRectFilledMultiColor(ImVec2(x0, ya), ImVec2(x1, yb), c_hi, c_hi, c_lo, c_lo);
  }
  for (std::size_t i = 0; i < ticks.count; ++i) {
    const LegendTick& t = ticks.ticks[i];
    const float f = span > 0 ? static_cast<float>((t.value - legend.lo) / span) : 0.0f;
    const float y = std::round(y_bottom - f * bar_h);
    dl->AddLine(ImVec2(x0 - tick_len, y), ImVec2(x0, y), text, 1.0f);
    const float w = ImGui::CalcTextSize(t.label).x;
    dl->AddText(ImVec2(x0 - tick_len - gap - w, y - 0.5f * font), text, t.label);
  }
  if (legend.data_range) {
    dl->AddText(ImVec2(b1.x - pad - range_w, y_bottom + 0.5f * font), text, range);
  }
}

}  // namespace gaittrust::render
