#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <gaittrust/render/opaque_fill.hpp>
#include <gaittrust/render/plot_widget.hpp>

namespace gaittrust::render {

std::vector<double> nice_ticks(double min, double max, int count) {
  std::vector<double> ticks;
  if (!(max > min) || count < 1) {
    return ticks;
  }
  const double raw = (max - min) / count;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  }
  for (double t = std::ceil(min / step) * step; t <= max + 1e-9 * step; t += step) {
    ticks.push_back(std::fabs(t) < 1e-12 * step ? 0.0 : t);
  }
  return ticks;
}

void zoom_view(PlotView& v, int axis, double about, double factor) {
  double& lo = axis == 0 ? v.x_lo : v.y_lo;
  double& hi = axis == 0 ? v.x_hi : v.y_hi;
  const double span = hi - lo;
  const double at = lo + std::clamp(about, 0.0, 1.0) * span;
  const double next = std::clamp(span * factor, kMinViewSpan, 1.0);
  lo = std::clamp(at - (at - lo) / span * next, 0.0, 1.0 - next);
  hi = lo + next;
}

void pan_view(PlotView& v, double dx, double dy) {
  auto move = [](double& lo, double& hi, double d) {
    const double span = hi - lo;
    lo = std::clamp(lo + d * span, 0.0, 1.0 - span);
    hi = lo + span;
  };
  move(v.x_lo, v.x_hi, dx);
  move(v.y_lo, v.y_hi, dy);
}

namespace {

void show_window(PlotAxis& a, double lo, double hi) {
  const double min = a.min, span = a.max - a.min;
  a.min = min + lo * span;
  a.max = min + hi * span;
}

}  // namespace

bool Plot::begin(const char* id, ImVec2 size, PlotAxis x, PlotAxis y, const PlotAxis* y2,
                 const PlotView* view) {
  x_ = std::move(x);
  y_ = std::move(y);
  has_y2_ = y2 != nullptr;
  if (y2) {
    y2_ = *y2;
  }
  if (!(y_.max > y_.min)) {
    y_.max = y_.min + 1.0;
  }
  if (has_y2_ && !(y2_.max > y2_.min)) {
    y2_.max = y2_.min + 1.0;
  }
  full_x_min_ = x_.min;
  full_x_max_ = x_.max;
  if (view) {
    show_window(x_, view->x_lo, view->x_hi);
    show_window(y_, view->y_lo, view->y_hi);
    show_window(y2_, view->y_lo, view->y_hi);
  }
  draw_ = ImGui::GetWindowDrawList();
  outer_min_ = ImGui::GetCursorScreenPos();
  outer_max_ = ImVec2(outer_min_.x + size.x, outer_min_.y + size.y);
  ImGui::PushID(id);
  ImGui::Dummy(size);
  const float font = ImGui::GetFontSize();
  // The legend's strip under the x axis' label, outside the plot area: it hides no data.
  const float legend_h =
      layout_legend(outer_min_.x + font * 0.5f, outer_max_.x - font * 0.5f, 0.2f * size.y);
  // The y axes' titles share the top row; where they would run into each other (a narrow plot,
  // a large UI scale) the right one goes on a second row.
  const float y_title_w = ImGui::CalcTextSize(y_.label.c_str()).x;
  const float y2_title_w = has_y2_ ? ImGui::CalcTextSize(y2_.label.c_str()).x : 0.0f;
  const bool titles_stacked = has_y2_ && y_title_w + font + y2_title_w > size.x;
  min_ = ImVec2(outer_min_.x + font * 4.0f, outer_min_.y + font * (titles_stacked ? 1.8f : 0.8f));
  max_ = ImVec2(outer_max_.x - (has_y2_ ? font * 4.0f : font),
                outer_max_.y - font * 2.6f - (legend_h > 0.0f ? legend_h + font * 0.2f : 0.0f));
  if (max_.x <= min_.x + 10 || max_.y <= min_.y + 10 || !ImGui::IsItemVisible()) {
    ImGui::PopID();
    draw_ = nullptr;
    return false;
  }
  const ImU32 frame = ImGui::GetColorU32(ImGuiCol_FrameBg);
  // The frame colour over the window's background, to which the frame is cleared where a panel
  // has none: one opaque colour, the same pixels (a plot in a popup would need PopupBg here).
  const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
  fill_opaque(draw_, min_, max_,
              blend_over(frame, ImGui::ColorConvertFloat4ToU32(ImVec4(bg.x, bg.y, bg.z, 1.0f))));
  draw_axes(y2_title_w, titles_stacked);
  const float strip = std::round(max_.y + font * 2.6f);
  for (int i = 0; i < legend_count_; ++i) {
    PlotRect& r = legend_[i].rect;
    r.min.y += strip;
    r.max.y += strip;
  }
  draw_legend();
  draw_->PushClipRect(min_, max_, true);
  dragging_any_ = false;
  label_count_ = clear_count_ = labels_dropped_ = 0;
  return true;
}

// The axes' titles, grid lines and tick labels (begin()): the titles first, and as many ticks as
// their labels have room for.
void Plot::draw_axes(float y2_title_w, bool titles_stacked) {
  const float font = ImGui::GetFontSize();
  const ImU32 grid = ImGui::GetColorU32(ImGuiCol_Border);
  const ImU32 text = ImGui::GetColorU32(ImGuiCol_Text);
  // The titles first: a tick label that would overlap one is left out.
  axis_text_count_ = 0;
  auto put_text = [&](ImVec2 at, const char* s, bool required) {
    const ImVec2 sz = ImGui::CalcTextSize(s);
    const PlotRect r{at, ImVec2(at.x + sz.x, at.y + sz.y)};
    for (int i = 0; i < axis_text_count_; ++i) {
      if (!required && r.overlaps(axis_text_[i])) {
        return;
      }
    }
    if (axis_text_count_ < kMaxAxisText) {
      axis_text_[axis_text_count_++] = r;
    }
    draw_->AddText(at, text, s);
  };
  const float xw = ImGui::CalcTextSize(x_.label.c_str()).x;
  put_text(ImVec2((min_.x + max_.x - xw) / 2, max_.y + font * 1.3f), x_.label.c_str(), true);
  put_text(ImVec2(outer_min_.x, outer_min_.y), y_.label.c_str(), true);
  if (has_y2_) {
    put_text(ImVec2(outer_max_.x - y2_title_w, outer_min_.y + (titles_stacked ? font : 0.0f)),
             y2_.label.c_str(), true);
  }
  // As many ticks as their labels have room for (at most 10 on x, 6 on y): labels a third of a
  // font height apart at least, so they never merge in a small plot.
  char buf[32];
  const float gap = font / 3.0f;
  auto label_of = [&](double t) {
    std::snprintf(buf, sizeof buf, "%g", t);
    return buf;
  };
  auto x_ticks = [&] {
    for (int count = 10;; --count) {
      std::vector<double> ticks = nice_ticks(x_.min, x_.max, count);
      bool apart = true;
      for (std::size_t i = 1; i < ticks.size() && apart; ++i) {
        const float w0 = ImGui::CalcTextSize(label_of(ticks[i - 1])).x;
        const float w1 = ImGui::CalcTextSize(label_of(ticks[i])).x;
        apart = to_screen(ticks[i], y_.min).x - to_screen(ticks[i - 1], y_.min).x >=
                0.5f * (w0 + w1) + gap;
      }
      if (apart || count <= 2) {
        return ticks;
      }
    }
  };
  auto y_ticks = [&](const PlotAxis& a, int axis) {
    for (int count = 6;; --count) {
      std::vector<double> ticks = nice_ticks(a.min, a.max, count);
      const bool apart =
          ticks.size() < 2 ||
          to_screen(x_.min, ticks[0], axis).y - to_screen(x_.min, ticks[1], axis).y >= font + gap;
      if (apart || count <= 2) {
        return ticks;
      }
    }
  };
  for (double t : x_ticks()) {
    const ImVec2 p = to_screen(t, y_.min);
    draw_->AddLine(ImVec2(p.x, min_.y), ImVec2(p.x, max_.y), grid);
    const float w = ImGui::CalcTextSize(label_of(t)).x;
    put_text(ImVec2(p.x - w / 2, max_.y + 2), buf, false);
  }
  for (double t : y_ticks(y_, 0)) {
    const ImVec2 p = to_screen(x_.min, t);
    draw_->AddLine(ImVec2(min_.x, p.y), ImVec2(max_.x, p.y), grid);
    const float w = ImGui::CalcTextSize(label_of(t)).x;
    put_text(ImVec2(min_.x - w - 4, p.y - font / 2), buf, false);
  }
  if (has_y2_) {
    for (double t : y_ticks(y2_, 1)) {
      const ImVec2 p = to_screen(x_.min, t, 1);
      put_text(ImVec2(max_.x + 4, p.y - font / 2), label_of(t), false);
    }
  }
}

ImVec2 Plot::to_screen(double x, double y, int axis) const {
  const PlotAxis& ya = axis == 1 ? y2_ : y_;
  const double fx = (x - x_.min) / (x_.max - x_.min);
  const double fy = (y - ya.min) / (ya.max - ya.min);
  return ImVec2(static_cast<float>(min_.x + fx * (max_.x - min_.x)),
                static_cast<float>(max_.y - fy * (max_.y - min_.y)));
}

double Plot::x_from_screen(float sx) const {
  return x_.min + (sx - min_.x) / (max_.x - min_.x) * (x_.max - x_.min);
}

double Plot::y_from_screen(float sy, int axis) const {
  const PlotAxis& ya = axis == 1 ? y2_ : y_;
  return ya.min + (max_.y - sy) / (max_.y - min_.y) * (ya.max - ya.min);
}

void Plot::bands(const std::vector<std::pair<double, double>>& ranges, ImU32 color) {
  if (!draw_) {
    return;
  }
  auto band = [&](double a, double b) {
    const ImVec2 p0 = to_screen(a, y_.max), p1 = to_screen(b, y_.min);
    // At least one pixel wide, so a narrow trusted window stays visible.
    draw_->AddRectFilled(p0, ImVec2(std::max(p1.x, p0.x + 1.0f), p1.y), color);
  };
  for (const auto& [a, b] : ranges) {
    if (a < b) {
      band(a, b);
    } else {
      band(a, full_x_max_);
      band(full_x_min_, b);
    }
  }
}

void Plot::line(const std::vector<double>& y, ImU32 color, float thickness, int axis) {
  if (!draw_ || y.empty()) {
    return;
  }
  const int n = static_cast<int>(y.size());
  const double full = full_x_max_ - full_x_min_;
  // Only the samples in view (and one either side), so a zoomed plot costs less, not more.
  const int i0 = std::clamp(static_cast<int>(std::floor((x_.min - full_x_min_) / full * n)), 0, n);
  const int i1 = std::clamp(static_cast<int>(std::ceil((x_.max - full_x_min_) / full * n)), i0, n);
  const int shown = i1 - i0;
  const int pixels = std::max(1, static_cast<int>(max_.x - min_.x));
  // Reused from frame to frame: no allocation once it has grown.
  thread_local std::vector<ImVec2> pts;
  pts.clear();
  if (shown <= 2000 || shown <= 2 * pixels) {
    for (int i = i0; i <= i1; ++i) {
      pts.push_back(to_screen(full_x_min_ + full * i / n, y[i % n], axis));
    }
  } else {
    // Above 2000 points (shared/notes: cost on llvmpipe), min and max per pixel column keep every
    // peak and dip of a long series.
    for (int c = 0; c < pixels; ++c) {
      const int s0 = i0 + static_cast<int>(static_cast<long long>(c) * shown / pixels);
      const int s1 =
          std::max(s0 + 1, i0 + static_cast<int>(static_cast<long long>(c + 1) * shown / pixels));
      double lo = y[s0 % n], hi = y[s0 % n];
      for (int s = s0; s < s1; ++s) {
        lo = std::min(lo, y[s % n]);
        hi = std::max(hi, y[s % n]);
      }
      const double x = x_.min + (x_.max - x_.min) * (c + 0.5) / pixels;
      pts.push_back(to_screen(x, lo, axis));
      pts.push_back(to_screen(x, hi, axis));
    }
  }
  draw_->AddPolyline(pts.data(), static_cast<int>(pts.size()), color, ImDrawFlags_None, thickness);
}

void Plot::fill_between(const std::vector<double>& lo, const std::vector<double>& hi, ImU32 color,
                        int axis) {
  if (!draw_ || lo.empty() || lo.size() != hi.size()) {
    return;
  }
  const int n = static_cast<int>(lo.size());
  const int pixels = std::max(1, static_cast<int>(max_.x - min_.x));
  // One quad a segment, or a column a pixel for long series (the extremes of its samples).
  const int columns = std::min(n, pixels);
  auto at = [&](int c, const std::vector<double>& y, bool low) {
    const int s0 = static_cast<int>(static_cast<long long>(c) * n / columns) % n;
    const int s1 = std::max(s0 + 1, static_cast<int>(static_cast<long long>(c + 1) * n / columns));
    double v = y[s0];
    for (int s = s0; s < std::min(s1, n); ++s) {
      v = low ? std::min(v, y[s]) : std::max(v, y[s]);
    }
    return v;
  };
  // Without the anti-aliased fringe: adjacent quads would double it into visible seams.
  const ImDrawListFlags flags = draw_->Flags;
  draw_->Flags &= ~ImDrawListFlags_AntiAliasedFill;
  for (int c = 0; c < columns; ++c) {
    const int d = (c + 1) % columns;
    // Over the data's x range (line() samples span it); the clip rectangle keeps the view.
    const double x0 = full_x_min_ + (full_x_max_ - full_x_min_) * c / columns;
    const double x1 = full_x_min_ + (full_x_max_ - full_x_min_) * (c + 1) / columns;
    draw_->AddQuadFilled(to_screen(x0, at(c, lo, true), axis), to_screen(x1, at(d, lo, true), axis),
                         to_screen(x1, at(d, hi, false), axis),
                         to_screen(x0, at(c, hi, false), axis), color);
  }
  draw_->Flags = flags;
}

void Plot::top_marks(const std::vector<double>& xs, ImU32 color) {
  if (!draw_) {
    return;
  }
  const float h = std::max(7.0f, ImGui::GetFontSize() * 0.7f);
  for (double x : xs) {
    const float sx = to_screen(x, y_.min).x;
    draw_->AddTriangleFilled(ImVec2(sx - h * 0.6f, min_.y), ImVec2(sx + h * 0.6f, min_.y),
                             ImVec2(sx, min_.y + h), color);
  }
}

bool Plot::drag_line(const char* id, double* value, bool horizontal, ImU32 color) {
  if (!draw_) {
    return false;
  }
  const float grab = 5.0f;
  const ImVec2 p = horizontal ? to_screen(x_.min, *value) : to_screen(*value, y_.min);
  ImGui::SetCursorScreenPos(horizontal ? ImVec2(min_.x, p.y - grab) : ImVec2(p.x - grab, min_.y));
  ImGui::InvisibleButton(
      id, horizontal ? ImVec2(max_.x - min_.x, 2 * grab) : ImVec2(2 * grab, max_.y - min_.y));
  const bool active = ImGui::IsItemActive();
  const bool hot = active || ImGui::IsItemHovered();
  if (hot) {
    ImGui::SetMouseCursor(horizontal ? ImGuiMouseCursor_ResizeNS : ImGuiMouseCursor_ResizeEW);
  }
  bool moved = false;
  const ImGuiIO& io = ImGui::GetIO();
  if (active && (horizontal ? io.MouseDelta.y : io.MouseDelta.x) != 0.0f) {
    *value = horizontal ? std::clamp(y_from_screen(io.MousePos.y), y_.min, y_.max)
                        : std::clamp(x_from_screen(io.MousePos.x), x_.min, x_.max);
    moved = true;
  }
  dragging_any_ = dragging_any_ || active;
  const ImVec2 q = horizontal ? to_screen(x_.min, *value) : to_screen(*value, y_.min);
  const ImVec2 a = horizontal ? ImVec2(min_.x, q.y) : ImVec2(q.x, min_.y);
  const ImVec2 b = horizontal ? ImVec2(max_.x, q.y) : ImVec2(q.x, max_.y);
  draw_->AddLine(a, b, color, hot ? 3.0f : 2.0f);
  return moved;
}

bool Plot::drag_hline(const char* id, double* y, ImU32 color, const char* label) {
  const bool moved = drag_line(id, y, true, color);
  // Scrolled off the plot (a zoomed or panned y range), the line is not drawn and neither is its
  // label, which would otherwise be pushed in at the edge as if the line were there.
  if (draw_ && *y >= y_.min && *y <= y_.max) {
    // Above the line at its left end, below it when the line is at the top; the markers'
    // labels placed after it keep clear of it.
    const ImVec2 q = to_screen(x_.min, *y);
    const ImVec2 size = ImGui::CalcTextSize(label);
    const float ty =
        std::clamp(q.y - size.y - 1, min_.y + 1, std::max(min_.y + 1, max_.y - size.y - 1));
    const PlotRect r{ImVec2(min_.x + 4, ty), ImVec2(min_.x + 4 + size.x, ty + size.y)};
    if (label_count_ < kMaxLabels) {
      labels_[label_count_++] = r;
    }
    draw_->AddText(r.min, color, label);
  }
  return moved;
}

bool Plot::drag_vline(const char* id, double* x, ImU32 color) {
  return drag_line(id, x, false, color);
}

bool Plot::place_label(const PlotRect& r) {
  if (r.min.x < min_.x + 1 || r.max.x > max_.x - 1 || r.min.y < min_.y + 1 ||
      r.max.y > max_.y - 1 || label_count_ >= kMaxLabels) {
    return false;
  }
  // A few pixels apart, so two labels never read as one.
  const PlotRect spaced{ImVec2(r.min.x - 3, r.min.y - 1), ImVec2(r.max.x + 3, r.max.y + 1)};
  for (int i = 0; i < label_count_; ++i) {
    if (spaced.overlaps(labels_[i])) {
      return false;
    }
  }
  for (int i = 0; i < clear_count_; ++i) {
    if (r.overlaps(clear_[i])) {
      return false;
    }
  }
  labels_[label_count_++] = r;
  return true;
}

void Plot::keep_clear(double x, double y) {
  if (!draw_ || clear_count_ >= kMaxLabels || x < x_.min || x > x_.max) {
    return;
  }
  const ImVec2 p = to_screen(x, y);
  const float r = std::max(4.5f, ImGui::GetFontSize() * 0.28f);
  clear_[clear_count_++] = PlotRect{ImVec2(p.x - r, p.y - r), ImVec2(p.x + r, p.y + r)};
}

void Plot::marker(double x, double y, ImU32 color, const std::string& label) {
  if (!draw_) {
    return;
  }
  if (x < x_.min || x > x_.max || y < y_.min || y > y_.max) {
    return;  // zoomed or panned away: its label would otherwise be pushed in at the edge
  }
  const ImVec2 p = to_screen(x, y);
  const float radius = std::max(4.5f, ImGui::GetFontSize() * 0.28f);
  draw_->AddCircleFilled(p, radius, color);
  // Beside the dot, clear of it (gap > radius), each place also tried pushed inside the plot
  // area (minima sit near its bottom edge, or at its right end).
  const ImVec2 size = ImGui::CalcTextSize(label.c_str());
  const float gap = radius + 1.5f;
  const float right = p.x + gap, left = p.x - gap - size.x;
  const float above = p.y - gap - size.y, below = p.y + gap, step = size.y + 2.0f;
  const std::array<ImVec2, 12> places = {ImVec2(right, above),
                                         ImVec2(left, above),
                                         ImVec2(right, above - step),
                                         ImVec2(left, above - step),
                                         ImVec2(right, below),
                                         ImVec2(left, below),
                                         ImVec2(right, above - 2 * step),
                                         ImVec2(left, above - 2 * step),
                                         ImVec2(right, above - 3 * step),
                                         ImVec2(left, above - 3 * step),
                                         ImVec2(right, below + step),
                                         ImVec2(left, below + step)};
  for (int pass = 0; pass < 2; ++pass) {
    for (const ImVec2& at : places) {
      ImVec2 a = at;
      if (pass == 1) {
        a.x = std::clamp(a.x, min_.x + 2, std::max(min_.x + 2, max_.x - size.x - 2));
        a.y = std::clamp(a.y, min_.y + 2, std::max(min_.y + 2, max_.y - size.y - 2));
      }
      if (place_label(PlotRect{a, ImVec2(a.x + size.x, a.y + size.y)})) {
        draw_->AddText(a, color, label.c_str());
        return;
      }
    }
  }
  ++labels_dropped_;  // no free place: the dot alone
}

bool Plot::hovered_x(double* x) const {
  if (!draw_) {
    return false;
  }
  const ImVec2 m = ImGui::GetIO().MousePos;
  if (m.x < min_.x || m.x > max_.x || m.y < min_.y || m.y > max_.y) {
    return false;
  }
  if (!ImGui::IsWindowHovered(ImGuiHoveredFlags_AllowWhenBlockedByActiveItem)) {
    return false;
  }
  *x = x_from_screen(m.x);
  return true;
}

void Plot::tooltip(const std::vector<std::string>& lines) {
  if (!draw_ || lines.empty() || dragging_any_) {
    return;
  }
  ImGui::BeginTooltip();
  for (const auto& l : lines) {
    ImGui::TextUnformatted(l.c_str());
  }
  ImGui::EndTooltip();
}

void Plot::point(double x, double y, ImU32 color, int axis) {
  if (draw_) {
    draw_->AddCircleFilled(to_screen(x, y, axis), 4.0f, color);
  }
}

void Plot::crosshair() {
  double x = 0.0;
  if (!hovered_x(&x) || dragging_any_) {
    return;
  }
  const ImVec2 m = ImGui::GetIO().MousePos;
  // Whole pixels: AddLine adds the half pixel itself, so the lines stay one pixel wide.
  const float mx = std::floor(m.x), my = std::floor(m.y);
  ImVec4 c = ImGui::GetStyle().Colors[ImGuiCol_Text];
  c.w = 0.45f;
  const ImU32 col = ImGui::ColorConvertFloat4ToU32(c);
  draw_->AddLine(ImVec2(mx, min_.y), ImVec2(mx, max_.y), col, 1.0f);
  draw_->AddLine(ImVec2(min_.x, my), ImVec2(max_.x, my), col, 1.0f);
}

PlotGestures Plot::gestures(PlotView& view) {
  PlotGestures g;
  if (!draw_) {
    return g;
  }
  // Submitted after the plot's items, so a draggable line under the mouse keeps it; the area
  // takes the left button too, so a drag on the plot never moves the window.
  ImGui::SetCursorScreenPos(min_);
  ImGui::InvisibleButton("##area", ImVec2(max_.x - min_.x, max_.y - min_.y),
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  const bool hovered = ImGui::IsItemHovered(), active = ImGui::IsItemActive();
  const ImGuiIO& io = ImGui::GetIO();
  const double w = max_.x - min_.x, h = max_.y - min_.y;
  const PlotView before = view;
  if (hovered && io.MouseWheel != 0.0f) {
    // One wheel notch shows 80 % of the range (zoom in), or 125 % of it (out).
    const double factor = std::pow(0.8, static_cast<double>(io.MouseWheel));
    if (io.KeyShift) {
      zoom_view(view, 1, (max_.y - io.MousePos.y) / h, factor);
    } else {
      zoom_view(view, 0, (io.MousePos.x - min_.x) / w, factor);
    }
  }
  const bool panning = active && (io.MouseDown[2] || (io.MouseDown[0] && io.KeyCtrl));
  if (panning && (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)) {
    // The data follows the mouse.
    pan_view(view, -io.MouseDelta.x / w, io.MouseDelta.y / h);
  }
  if (hovered && io.MouseDoubleClicked[0]) {
    view = PlotView{};
  }
  const float drag = io.MouseDragThreshold;
  g.context_menu =
      hovered && ImGui::IsMouseReleased(1) && io.MouseDragMaxDistanceSqr[1] < drag * drag;
  g.view_changed = !(view == before);
  return g;
}

void Plot::legend_entry(const char* name, ImU32 color, LegendMark mark, bool dimmed,
                        const char* short_name) {
  if (legend_count_ >= kMaxLegend) {
    return;
  }
  LegendEntry& e = legend_[legend_count_++];
  std::snprintf(e.name.data(), e.name.size(), "%s", name);
  std::snprintf(e.short_name.data(), e.short_name.size(), "%s", short_name ? short_name : name);
  e.color = color;
  e.mark = mark;
  e.dimmed = dimmed;
}

namespace {

struct LegendMetrics {
  float font, pad, swatch, row, gap;
};

LegendMetrics legend_metrics() {
  const float font = ImGui::GetFontSize();
  return {font, std::round(font * 0.3f), std::round(font * 1.2f), std::round(font * 1.3f),
          std::round(font * 0.6f)};
}

}  // namespace

const char* Plot::LegendEntry::text() const {
  return shown == LegendText::full ? name.data()
                                   : (shown == LegendText::short_name ? short_name.data() : "");
}

float Plot::layout_legend(float left, float right, float max_height) {
  legend_clicked_ = -1;
  if (legend_count_ == 0) {
    return 0.0f;
  }
  const LegendMetrics m = legend_metrics();
  // The names in full, else the short ones, else the swatches alone (the tooltip names them):
  // the first that fits in max_height.
  float height = 0.0f;
  for (const LegendText level : {LegendText::full, LegendText::short_name, LegendText::none}) {
    // Rows from 0 down; begin() moves them under the x axis' label once the plot area is known.
    float x = left, y = 0.0f;
    for (int i = 0; i < legend_count_; ++i) {
      LegendEntry& e = legend_[i];
      e.shown = level;
      const float text_w =
          level == LegendText::none ? 0.0f : m.pad + ImGui::CalcTextSize(e.text()).x;
      const float w = 2 * m.pad + m.swatch + text_w;
      if (x > left && x + w > right) {
        x = left;
        y += m.row;
      }
      e.rect = PlotRect{ImVec2(x, y), ImVec2(x + w, y + m.row)};
      x += w + (level == LegendText::none ? m.pad : m.gap);
    }
    height = y + m.row;
    if (height <= max_height) {
      break;
    }
  }
  return height;
}

void Plot::draw_legend() {
  const LegendMetrics m = legend_metrics();
  const ImU32 text = ImGui::GetColorU32(ImGuiCol_Text);
  const ImU32 faint = ImGui::GetColorU32(ImGuiCol_TextDisabled);
  for (int i = 0; i < legend_count_; ++i) {
    const LegendEntry& e = legend_[i];
    const PlotRect& r = e.rect;
    // Each entry a button: a click hides or shows its series (the caller keeps that state).
    ImGui::SetCursorScreenPos(r.min);
    ImGui::PushID(i);
    if (ImGui::InvisibleButton("##legend", ImVec2(r.max.x - r.min.x, r.max.y - r.min.y))) {
      legend_clicked_ = i;
    }
    const bool hovered = ImGui::IsItemHovered();
    ImGui::PopID();
    if (hovered) {
      ImGui::SetMouseCursor(ImGuiMouseCursor_Hand);
      draw_->AddRectFilled(r.min, r.max, ImGui::GetColorU32(ImGuiCol_HeaderHovered));
      ImGui::SetTooltip("%s: %s", e.name.data(),
                        e.dimmed ? "hidden, click to show" : "click to hide");
    }
    // A hidden series' entry: its swatch at a third of its opacity, its name faint.
    ImU32 color = e.color;
    if (e.dimmed) {
      const ImU32 a = (color >> IM_COL32_A_SHIFT) & 0xFF;
      color = (color & ~IM_COL32_A_MASK) | ((a / 3) << IM_COL32_A_SHIFT);
    }
    const float y0 = r.min.y, yc = std::round(y0 + m.row * 0.5f);
    const float x0 = r.min.x + m.pad;
    switch (e.mark) {
      case LegendMark::line:
        draw_->AddLine(ImVec2(x0, yc), ImVec2(x0 + m.swatch, yc), color, 2.0f);
        break;
      case LegendMark::band: {
        // Bands are faint by design: the swatch gets an outline of the same hue.
        const ImU32 outline =
            e.dimmed ? (color | (0x55u << IM_COL32_A_SHIFT)) : (color | IM_COL32_A_MASK);
        draw_->AddRectFilled(ImVec2(x0, y0 + 3), ImVec2(x0 + m.swatch, y0 + m.row - 3), color);
        draw_->AddRect(ImVec2(x0, y0 + 3), ImVec2(x0 + m.swatch, y0 + m.row - 3), outline);
        break;
      }
      case LegendMark::dot:
        draw_->AddCircleFilled(ImVec2(x0 + m.swatch * 0.5f, yc), std::max(4.0f, m.font * 0.25f),
                               color);
        break;
    }
    if (e.shown != LegendText::none) {
      draw_->AddText(ImVec2(x0 + m.swatch + m.pad, y0 + (m.row - m.font) * 0.5f),
                     e.dimmed ? faint : text, e.text());
    }
  }
}

void Plot::end() {
  if (draw_) {
    draw_->PopClipRect();
    draw_->AddRect(min_, max_, ImGui::GetColorU32(ImGuiCol_Border));
    ImGui::SetCursorScreenPos(ImVec2(outer_min_.x, outer_max_.y));
    ImGui::PopID();
  }
  draw_ = nullptr;
}

}  // namespace gaittrust::render
