#pragma once
// A small, reusable 2D plot on ImGui draw lists (ImPlot is not packaged for Debian 12): x in a
// fixed range, a left and an optional right y axis, line series decimated to min/max per pixel,
// shaded x bands, draggable horizontal and vertical lines, labelled markers laid out so their
// labels never overlap, a clickable legend outside the plot area, a crosshair and a tooltip;
// optionally zoomed and panned with the mouse (PlotView, gestures()). Immediate mode: call begin(),
// then the items, then end(), every frame.
#include <imgui.h>

#include <array>
#include <string>
#include <vector>

namespace gaittrust::render {

// A screen rectangle (pixels): where a label or a legend entry was drawn.
struct PlotRect {
  ImVec2 min, max;
  bool overlaps(const PlotRect& o) const {
    return min.x < o.max.x && o.min.x < max.x && min.y < o.max.y && o.min.y < max.y;
  }
  bool contains(ImVec2 p) const {
    return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y;
  }
};

// How a legend entry shows its series: a line, a shaded band, or a dot (markers).
enum class LegendMark { line, band, dot };

struct PlotAxis {
  double min = 0.0;
  double max = 1.0;
  std::string label;
};

// The visible part of a plot, kept by its caller between frames (a panel's view state, never a
// document). Each axis is a window [lo, hi] on the full range begin() is given, in fractions of
// it: 0..1 shows everything. The y window applies to both y axes alike, so a zoomed axis keeps
// following its data when the data's range changes.
struct PlotView {
  double x_lo = 0.0, x_hi = 1.0;
  double y_lo = 0.0, y_hi = 1.0;
  bool operator==(const PlotView&) const = default;
  bool full() const { return *this == PlotView{}; }
  // The visible part of [min, max] on x (data units).
  double x_min(double min, double max) const { return min + x_lo * (max - min); }
  double x_max(double min, double max) const { return min + x_hi * (max - min); }
};

// The narrowest window a zoom goes to, as a fraction of the full range.
inline constexpr double kMinViewSpan = 1e-4;
// Zooms one axis (0 = x, 1 = y) by `factor` (< 1 zooms in) about the point at fraction `about`
// of the visible window, which stays where it is; the window stays inside the full range.
void zoom_view(PlotView& v, int axis, double about, double factor);
// Moves the window by (dx, dy) visible widths and heights, stopping at the full range's ends.
void pan_view(PlotView& v, double dx, double dy);

// What the mouse did to the plot area in gestures().
struct PlotGestures {
  bool view_changed = false;
  bool context_menu = false;  // right click (released without a drag) over the plot area
};

class Plot {
 public:
  // Names a series in the legend; call before begin(). The legend is a strip of entries under
  // the x axis' label, outside the plot area (it hides no data), wrapped into rows; where the
  // full names would take more than a fifth of the widget's height (a narrow plot, a large UI
  // scale) it shows the short names, and where those would too, the swatches alone (hovering an
  // entry names it). Its sizes follow the font. Each entry is a button: legend_clicked() says
  // which was clicked this frame. `dimmed`: the series is hidden, the entry drawn faded. Names
  // are copied (up to 47 bytes); entries beyond kMaxLegend are dropped. Fixed storage: no
  // allocation a frame.
  static constexpr int kMaxLegend = 12;
  void legend_entry(const char* name, ImU32 color, LegendMark mark = LegendMark::line,
                    bool dimmed = false, const char* short_name = nullptr);
  // After begin(): the entry (its index in the order given) clicked this frame, or -1.
  int legend_clicked() const { return legend_clicked_; }
  // After begin(): where entry i is drawn.
  PlotRect legend_rect(int i) const { return legend_[i].rect; }
  int legend_count() const { return legend_count_; }

  // Returns false (and draws nothing more) when the plot is clipped away. `view`: the part of the
  // axes shown (all of them without one).
  bool begin(const char* id, ImVec2 size, PlotAxis x, PlotAxis y, const PlotAxis* y2 = nullptr,
             const PlotView* view = nullptr);
  // Vertical bands [begin, end) in x (begin > end wraps around the x range), one strip each.
  void bands(const std::vector<std::pair<double, double>>& ranges, ImU32 color);
  // y[i] at x = x_min + (x_max - x_min) * i / n (a periodic sampled curve); axis 1 = right.
  void line(const std::vector<double>& y, ImU32 color, float thickness = 2.0f, int axis = 0);
  // The band between lo[i] and hi[i], sampled as line() samples (the same n for both).
  void fill_between(const std::vector<double>& lo, const std::vector<double>& hi, ImU32 color,
                    int axis = 0);
  // Small triangles pointing down from the plot area's top edge at these x: samples off the top.
  void top_marks(const std::vector<double>& xs, ImU32 color);
  // A draggable horizontal line on the left axis; returns true while it moved this frame.
  bool drag_hline(const char* id, double* y, ImU32 color, const char* label);
  // A draggable vertical line; returns true while it moved this frame.
  bool drag_vline(const char* id, double* x, ImU32 color);
  // A dot with a label beside it. The label goes to the first place, of above right, above left,
  // a row higher, below right, below left and higher rows, that lies inside the plot area (as is,
  // then pushed inside) and comes no closer than a few pixels to a label or a kept-clear point
  // placed before it; with none free it is dropped (the dot stays).
  void marker(double x, double y, ImU32 color, const std::string& label);
  // A point (a marker's dot to come) that later labels keep clear of.
  void keep_clear(double x, double y);
  // The labels drawn so far (markers' and the horizontal line's), and those dropped for room.
  static constexpr int kMaxLabels = 32;
  int label_count() const { return label_count_; }
  PlotRect label_rect(int i) const { return labels_[i]; }
  int labels_dropped() const { return labels_dropped_; }
  // The axes' titles and tick labels drawn (after begin()): tick labels are thinned to the room
  // they have and left out where they would overlap a title, so none of these overlap.
  static constexpr int kMaxAxisText = 40;
  int axis_text_count() const { return axis_text_count_; }
  PlotRect axis_text_rect(int i) const { return axis_text_[i]; }
  // Call after the items: a tooltip line per entry when the mouse is over the plot area.
  void tooltip(const std::vector<std::string>& lines);
  // A thin vertical and horizontal line through the mouse while it is over the plot area (and no
  // line is dragged).
  void crosshair();
  // A dot at (x, y) on an axis, no label.
  void point(double x, double y, ImU32 color, int axis = 0);
  // The mouse gestures of a zoomable plot; call last, just before end() (the plot area takes the
  // mouse where no item above it does). Wheel: zoom x about the cursor; Shift+wheel: zoom y;
  // middle drag, or Ctrl+left drag: pan; double click: the full range again. Left click and drag
  // stay with the items (the draggable lines). The new view shows from the next frame.
  PlotGestures gestures(PlotView& view);
  // The x under the mouse, if it is over the plot area.
  bool hovered_x(double* x) const;
  void end();

  // The plotting area (inside the axes), valid after begin().
  PlotRect area() const { return PlotRect{min_, max_}; }
  ImVec2 to_screen(double x, double y, int axis = 0) const;
  double x_from_screen(float sx) const;
  double y_from_screen(float sy, int axis = 0) const;

 private:
  bool drag_line(const char* id, double* value, bool horizontal, ImU32 color);
  void draw_axes(float y2_title_w, bool titles_stacked);
  // Lays the legend out in rows between left and right, names as long as fit in max_height;
  // returns the strip's height.
  float layout_legend(float left, float right, float max_height);
  void draw_legend();
  // Takes a label's place if it is inside the plot area and free; false if not.
  bool place_label(const PlotRect& r);

  enum class LegendText { full, short_name, none };
  struct LegendEntry {
    std::array<char, 48> name{};
    std::array<char, 24> short_name{};
    LegendText shown = LegendText::full;
    const char* text() const;
    ImU32 color = 0;
    LegendMark mark = LegendMark::line;
    bool dimmed = false;
    PlotRect rect{};
  };
  std::array<LegendEntry, kMaxLegend> legend_{};
  int legend_count_ = 0;
  int legend_clicked_ = -1;
  std::array<PlotRect, kMaxLabels> labels_{};
  int label_count_ = 0;
  std::array<PlotRect, kMaxLabels> clear_{};  // points labels keep clear of
  int clear_count_ = 0;
  int labels_dropped_ = 0;
  std::array<PlotRect, kMaxAxisText> axis_text_{};
  int axis_text_count_ = 0;

  ImDrawList* draw_ = nullptr;
  ImVec2 outer_min_, outer_max_, min_, max_;    // whole widget and the plotting area
  PlotAxis x_, y_, y2_;                         // the visible ranges
  double full_x_min_ = 0.0, full_x_max_ = 1.0;  // the data's x range (line() samples span it)
  bool has_y2_ = false;
  bool dragging_any_ = false;
};

// "Nice" tick values covering [min, max] (about `count` of them).
std::vector<double> nice_ticks(double min, double max, int count);

}  // namespace gaittrust::render
