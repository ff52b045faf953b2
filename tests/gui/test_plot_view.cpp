// The deviation plot's zoom, pan, double click and export, headless: mouse input into a
// real ImGui context drives the same code the window runs; exports go through the action queue.
#include <gtest/gtest.h>
#include <imgui.h>
#include <stb_image.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gaittrust/io/curve_csv.hpp>
#include <gaittrust/render/deviation_plot.hpp>
#include <gaittrust/render/plot_widget.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "../support/shared_helpers.hpp"
#include "gui/ui_theme.hpp"
#include "gui/workbench.hpp"
#include "headless_imgui.hpp"

using namespace gaittrust;
using gaittrust::headless::HeadlessImGui;
using render::PlotView;

using test_support::slurp;

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) {
    out.push_back(l);
  }
  return out;
}

// The phase a point at fraction f of the visible window shows.
double phase_at(const PlotView& v, double f) {
  return v.x_lo + f * (v.x_hi - v.x_lo);
}

// A workbench drawn twice (the layout settles), the plot area known.
struct PlotBench {
  HeadlessImGui imgui;
  gui::Workbench wb;
  double t = 0.0;
  std::array<float, 4> area{};
  PlotBench() {
    frame();
    frame();
    area = wb.drawn.items.at("deviation plot");
  }
  void frame() { imgui.frame(wb, t += 0.1); }
  ImVec2 at(float fx, float fy) const {
    return ImVec2(area[0] + fx * (area[2] - area[0]), area[1] + fy * (area[3] - area[1]));
  }
  // Mouse moves over the plot for a frame (ImGui 1.86 reads input once a frame).
  void hover(ImVec2 p) {
    ImGui::GetIO().MousePos = p;
    frame();
  }
  void wheel(ImVec2 p, float notches, bool shift = false) {
    hover(p);
    ImGuiIO& io = ImGui::GetIO();
    io.KeyShift = shift;
    io.MouseWheel = notches;
    frame();
    io.MouseWheel = 0.0f;
    io.KeyShift = false;
    frame();
  }
  // Presses `button` at `from`, moves in steps to `to`, releases.
  void drag(int button, ImVec2 from, ImVec2 to, bool ctrl = false) {
    ImGuiIO& io = ImGui::GetIO();
    hover(from);
    io.KeyCtrl = ctrl;
    io.MouseDown[button] = true;
    frame();
    for (int s = 1; s <= 4; ++s) {
      io.MousePos = ImVec2(from.x + (to.x - from.x) * s / 4, from.y + (to.y - from.y) * s / 4);
      frame();
    }
    io.MouseDown[button] = false;
    frame();
    io.KeyCtrl = false;
  }
  void click(int button, ImVec2 p) {
    ImGuiIO& io = ImGui::GetIO();
    hover(p);
    io.MouseDown[button] = true;
    frame();
    io.MouseDown[button] = false;
    frame();
  }
};

}  // namespace

TEST(PlotView, ZoomKeepsThePointUnderTheCursorAndStaysInRange) {
  PlotView v;
  render::zoom_view(v, 0, 0.25, 0.5);
  EXPECT_DOUBLE_EQ(v.x_hi - v.x_lo, 0.5);
  EXPECT_DOUBLE_EQ(phase_at(v, 0.25), 0.25);  // the cursor's phase did not move
  EXPECT_EQ(v.y_lo, 0.0);
  EXPECT_EQ(v.y_hi, 1.0);
  render::zoom_view(v, 0, 0.9, 1e-9);  // no narrower than kMinViewSpan
  EXPECT_NEAR(v.x_hi - v.x_lo, render::kMinViewSpan, 1e-15);
  render::zoom_view(v, 0, 0.5, 1e9);  // no wider than everything
  EXPECT_TRUE(v.full());
  // At an edge, a zoom out stays inside [0, 1].
  PlotView e{0.0, 0.2, 0.0, 1.0};
  render::zoom_view(e, 0, 0.0, 2.0);
  EXPECT_DOUBLE_EQ(e.x_lo, 0.0);
  EXPECT_DOUBLE_EQ(e.x_hi, 0.4);
  render::pan_view(e, -3.0, 0.0);  // stops at the start
  EXPECT_DOUBLE_EQ(e.x_lo, 0.0);
  render::pan_view(e, 0.5, 0.0);  // half a window
  EXPECT_DOUBLE_EQ(e.x_lo, 0.2);
  EXPECT_DOUBLE_EQ(e.x_hi, 0.6);
  render::pan_view(e, 10.0, 0.0);  // stops at the end
  EXPECT_DOUBLE_EQ(e.x_hi, 1.0);
}

TEST(PlotView, InterpolatedReadoutLiesOnTheCurve) {
  const std::vector<double> y = {0.0, 10.0, 4.0, 2.0};
  EXPECT_DOUBLE_EQ(render::sample_at_phase(y, 0.25), 10.0);  // on a sample
  EXPECT_DOUBLE_EQ(render::sample_at_phase(y, 0.375), 7.0);  // half way
  EXPECT_DOUBLE_EQ(render::sample_at_phase(y, 0.875), 1.0);  // wraps to sample 0
}

TEST(PlotView, WheelDragAndDoubleClickChangeAndRestoreTheView) {
  PlotBench b;
  const long long revision = b.wb.doc.revision();
  ASSERT_TRUE(b.wb.view.plot.full());

  // Wheel up at a quarter of the width: x zooms in about that phase, y stays.
  b.wheel(b.at(0.25f, 0.5f), 2.0f);
  PlotView v = b.wb.view.plot;
  EXPECT_NEAR(v.x_hi - v.x_lo, 0.64, 1e-9);  // 0.8 per notch
  EXPECT_NEAR(phase_at(v, 0.25), 0.25, 2e-3);
  EXPECT_EQ(v.y_lo, 0.0);
  EXPECT_EQ(v.y_hi, 1.0);

  // Shift+wheel zooms y only.
  b.wheel(b.at(0.5f, 0.5f), 1.0f, true);
  EXPECT_EQ(b.wb.view.plot.x_lo, v.x_lo);
  EXPECT_NEAR(b.wb.view.plot.y_hi - b.wb.view.plot.y_lo, 0.8, 1e-9);
  v = b.wb.view.plot;

  // Middle drag a tenth of the width to the right: the data follows, the window moves left.
  b.drag(2, b.at(0.6f, 0.5f), b.at(0.7f, 0.5f));
  EXPECT_LT(b.wb.view.plot.x_lo, v.x_lo);
  EXPECT_NEAR(v.x_lo - b.wb.view.plot.x_lo, 0.1 * (v.x_hi - v.x_lo), 2e-3);
  EXPECT_NEAR(b.wb.view.plot.x_hi - b.wb.view.plot.x_lo, v.x_hi - v.x_lo, 1e-12);
  v = b.wb.view.plot;

  // Ctrl+left drag pans too, and the phase cursor stays where it was.
  const double phase = b.wb.view.phase;
  b.drag(0, b.at(0.6f, 0.5f), b.at(0.5f, 0.5f), true);
  EXPECT_GT(b.wb.view.plot.x_lo, v.x_lo);
  EXPECT_EQ(b.wb.view.phase, phase);

  // A plain left drag on the background is neither a pan nor a zoom.
  v = b.wb.view.plot;
  b.drag(0, b.at(0.6f, 0.6f), b.at(0.4f, 0.6f));
  EXPECT_EQ(b.wb.view.plot, v);

  // Double click: the whole cycle again.
  b.click(0, b.at(0.5f, 0.5f));
  b.click(0, b.at(0.5f, 0.5f));
  EXPECT_TRUE(b.wb.view.plot.full());

  // None of it touched the document.
  EXPECT_EQ(b.wb.doc.revision(), revision);
  EXPECT_FALSE(b.wb.doc.dirty());
  EXPECT_FALSE(b.wb.doc.can_undo());
}

TEST(PlotView, ThresholdLineStillDragsInAZoomedPlot) {
  PlotBench b;
  b.wheel(b.at(0.5f, 0.5f), 3.0f);
  const PlotView v = b.wb.view.plot;
  const double before = b.wb.doc.rule().threshold_deg;
  // The threshold line's screen height in the zoomed (x only) plot: y is the full range.
  b.frame();
  const auto& area = b.area;
  const double top = std::max(5.0, std::ceil(b.wb.curve.max_deviation_deg() * 1.1 / 5.0) * 5.0);
  const float y = static_cast<float>(area[3] - before / top * (area[3] - area[1]));
  b.drag(0, ImVec2(b.at(0.5f, 0.f).x, y), ImVec2(b.at(0.5f, 0.f).x, y - 30.0f));
  b.frame();
  EXPECT_GT(b.wb.doc.rule().threshold_deg, before);
  EXPECT_EQ(b.wb.view.plot, v);  // the drag was the line's, not a pan
}

TEST(PlotView, ExportedCsvHoldsExactlyTheVisibleRows) {
  gui::Workbench wb;
  const auto dir = std::filesystem::temp_directory_path() / "gaittrust_plot_export";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const PlotView view{0.25, 0.5, 0.0, 1.0};
  const std::string path = (dir / "visible.csv").string();
  wb.actions.push(gui::action::ExportPlot{path, gui::action::PlotExportFormat::csv, view});
  wb.apply_actions(gui::Workbench::OnError::rethrow);
  const auto got = lines_of(slurp(path));
  const auto all = lines_of(io::format_curve_csv(wb.curve));
  ASSERT_GE(got.size(), 2u);
  EXPECT_EQ(got[0], all[0]);
  // Row i (line i + 1 of the whole file) is in, exactly when its phase i / n is in [0.25, 0.5].
  std::vector<std::string> expected = {all[0]};
  for (int i = 0; i < wb.curve.samples; ++i) {
    const double p = static_cast<double>(i) / wb.curve.samples;
    if (p >= 0.25 && p <= 0.5) {
      expected.push_back(all[static_cast<std::size_t>(i) + 1]);
    }
  }
  EXPECT_EQ(got, expected);
  EXPECT_EQ(got.size(), static_cast<std::size_t>(wb.curve.samples / 4 + 1) + 1);  // 250..500
  EXPECT_NE(wb.status.find(path), std::string::npos);

  // The PNG: a figure of the plot, written whole.
  const std::string png = (dir / "visible.png").string();
  wb.actions.push(gui::action::ExportPlot{png, gui::action::PlotExportFormat::png, view});
  wb.apply_actions(gui::Workbench::OnError::rethrow);
  const std::string bytes = slurp(png);
  ASSERT_GT(bytes.size(), 24u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  // IHDR: width and height, big endian, at bytes 16 and 20.
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(bytes[at]) << 24) |
           (static_cast<unsigned char>(bytes[at + 1]) << 16) |
           (static_cast<unsigned char>(bytes[at + 2]) << 8) |
           static_cast<unsigned char>(bytes[at + 3]);
  };
  EXPECT_EQ(be32(16), 1200u);
  EXPECT_EQ(be32(20), 600u);
  // The range is drawn: the whole cycle is another picture.
  const std::string whole = (dir / "whole.png").string();
  wb.actions.push(gui::action::ExportPlot{whole, gui::action::PlotExportFormat::png, PlotView{}});
  wb.apply_actions(gui::Workbench::OnError::rethrow);
  EXPECT_NE(slurp(whole), bytes);

  // A file that cannot be written: the status bar and the message say so, nothing throws.
  wb.actions.push(gui::action::ExportPlot{(dir / "no" / "such" / "x.csv").string(),
                                          gui::action::PlotExportFormat::csv, view});
  wb.apply_actions();
  EXPECT_NE(wb.message.find("x.csv"), std::string::npos) << wb.message;
  EXPECT_EQ(wb.status, wb.message);
}

TEST(PlotView, RightClickMenuExportsTheVisibleRangeThroughTheAction) {
  PlotBench b;
  const auto dir = std::filesystem::temp_directory_path() / "gaittrust_plot_menu";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  b.wb.ui.last_folder = dir.string();  // the typed path starts there
  b.wb.dialog.chooser = gui::Chooser::typed;
  b.wheel(b.at(0.5f, 0.5f), 4.0f);
  const PlotView v = b.wb.view.plot;
  ASSERT_FALSE(v.full());

  b.click(1, b.at(0.5f, 0.5f));
  ASSERT_TRUE(b.wb.drawn.items.count("Export CSV..."));
  const auto& item = b.wb.drawn.items.at("Export CSV...");
  b.click(0, ImVec2(0.5f * (item[0] + item[2]), 0.5f * (item[1] + item[3])));
  b.frame();
  ASSERT_TRUE(b.wb.dialog.asking());
  EXPECT_EQ(b.wb.dialog.purpose(), gui::FilePurpose::export_plot_csv);
  const std::string expected_path = (dir / (b.wb.doc.gait().name + ".plot.csv")).string();
  EXPECT_EQ(b.wb.dialog.typed_path, expected_path);

  // Enter in the typed path: the answer becomes ExportPlot with the view at that moment.
  ImGuiIO& io = ImGui::GetIO();
  io.KeyMap[ImGuiKey_Enter] = 257;
  for (int i = 0; i < 10 && !std::filesystem::exists(expected_path); ++i) {
    io.KeysDown[257] = true;
    b.frame();
    io.KeysDown[257] = false;
    b.frame();
  }
  ASSERT_TRUE(std::filesystem::exists(expected_path)) << b.wb.status;
  EXPECT_EQ(slurp(expected_path), io::format_curve_csv_range(b.wb.curve, v.x_lo, v.x_hi));
  EXPECT_EQ(b.wb.view.plot, v);
  EXPECT_FALSE(b.wb.doc.dirty());
}

TEST(PlotView, MarkersZoomedAwayAreNotDrawn) {
  // Before the fix, a minimum outside the visible range still drew its dot and, pushed in at the
  // plot's edge, its label over the minima in view.
  HeadlessImGui imgui;
  ImGui::NewFrame();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(800, 400));
  ImGui::Begin("plot");
  render::Plot plot;
  const PlotView view{0.0, 0.5, 0.0, 1.0};
  ASSERT_TRUE(plot.begin("##p", ImVec2(780, 360), render::PlotAxis{0.0, 1.0, "x"},
                         render::PlotAxis{0.0, 1.0, "y"}, nullptr, &view));
  const ImDrawList* dl = ImGui::GetWindowDrawList();
  const int v0 = dl->VtxBuffer.Size;
  plot.marker(0.75, 0.5, IM_COL32_WHITE, "0.75 out of view");
  EXPECT_EQ(dl->VtxBuffer.Size, v0);
  plot.marker(0.25, 0.5, IM_COL32_WHITE, "0.25 in view");
  EXPECT_GT(dl->VtxBuffer.Size, v0);
  plot.end();
  ImGui::End();
  ImGui::Render();
}

namespace {

// One frame of the deviation plot alone in a window of `size`, at a font scale (UI scale 1.5 draws
// the font 1.5 times as large), with what it reported.
struct LonePlot {
  HeadlessImGui imgui;
  render::DeviationPlotChange change;
  void draw(const render::DeviationPlotInput& in, render::DeviationPlotState state, ImVec2 size,
            float font_scale = 1.0f, bool interactive = true) {
    ImGui::GetIO().FontGlobalScale = font_scale;
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(size.x + 20, size.y + 20));
    ImGui::Begin("plot", nullptr, ImGuiWindowFlags_NoDecoration);
    change = render::draw_deviation_plot("##p", size, in, state, interactive);
    ImGui::End();
    ImGui::Render();
  }
};

// The deviation axis' top as draw_deviation_plot chooses it (no recorded curve).
double deviation_top_deg(const DeviationCurve& c) {
  return std::max(5.0, std::ceil(std::min(180.0, c.max_deviation_deg() * 1.1) / 5.0) * 5.0);
}

// Vertices of exactly this colour in everything the last frame drew.
int vertices_of_colour(ImU32 colour) {
  int n = 0;
  const ImDrawData* d = ImGui::GetDrawData();
  for (int l = 0; l < d->CmdListsCount; ++l) {
    for (const ImDrawVert& v : d->CmdLists[l]->VtxBuffer) {
      n += v.col == colour;
    }
  }
  return n;
}

}  // namespace

TEST(PlotLegend, LiesOutsideThePlotAreaAndCoversNoSamplesAtScale1And15) {
  // Before the fix the legend sat inside the plot's top-right corner, over the speed curve and
  // (at UI scale 1.5, or with a recorded curve and spikes) over a large part of the plot.
  gui::Workbench wb;
  wb.recompute();
  // The panel's size at 1280x800, and a narrow one (the names shorten, then go to the tooltip).
  for (const auto& [scale, width] : {std::pair{1.0f, 540.0f}, std::pair{1.5f, 540.0f},
                                     std::pair{1.0f, 300.0f}, std::pair{1.5f, 300.0f}}) {
    SCOPED_TRACE(testing::Message() << "scale " << scale << ", width " << width);
    LonePlot p;
    render::DeviationPlotInput in;
    in.curve = &wb.curve;
    in.trust = &wb.table;
    in.minima = &wb.minima;
    p.draw(in, {0.0, wb.doc.rule().threshold_deg, PlotView{}}, ImVec2(width, 330), scale);
    const auto& ch = p.change;
    ASSERT_GE(ch.legend_count, 5);  // deviation, speed, trusted, threshold, minima
    const render::PlotRect a = ch.area;
    EXPECT_GT(a.max.y - a.min.y, 0.5f * 330);  // the plot keeps most of the height
    // Every sample of the deviation and the speed curve, on screen.
    const double top = deviation_top_deg(wb.curve);
    const double w = a.max.x - a.min.x, h = a.max.y - a.min.y;
    int samples = 0, covered = 0;
    for (int i = 0; i < wb.curve.samples; ++i) {
      const float x = static_cast<float>(a.min.x + wb.curve.phase(i) * w);
      for (const double fy : {wb.curve.deviation_deg[i] / top,
                              wb.curve.angular_speed_deg_s(i) / ch.speed_axis_max_deg_s}) {
        const ImVec2 s(x, static_cast<float>(a.max.y - std::min(fy, 1.0) * h));
        ++samples;
        for (int e = 0; e < ch.legend_count; ++e) {
          if (ch.legend_rects[e].contains(s)) {
            ++covered;
            break;
          }
        }
      }
    }
    EXPECT_LE(covered, samples / 100) << covered << " of " << samples << " samples covered";
    // ... nor any of the plot area; the entries side by side, inside the widget, as tall as a
    // line of text at this scale.
    for (int e = 0; e < ch.legend_count; ++e) {
      const render::PlotRect& r = ch.legend_rects[e];
      EXPECT_FALSE(r.overlaps(a)) << "entry " << e;
      EXPECT_GE(r.min.x, 0.0f);
      EXPECT_LE(r.max.x, width + 10.0f);
      EXPECT_NEAR(r.max.y - r.min.y, std::round(ImGui::GetFontSize() * 1.3f), 1.0f);
      for (int f = e + 1; f < ch.legend_count; ++f) {
        EXPECT_FALSE(r.overlaps(ch.legend_rects[f])) << e << " and " << f;
      }
    }
  }
}

TEST(PlotLegend, ClickingAnEntryHidesAndShowsItsSeriesAsViewState) {
  PlotBench b;
  const long long revision = b.wb.doc.revision();
  ASSERT_TRUE(b.wb.drawn.items.count("plot legend speed"));
  constexpr ImU32 kSpeed = IM_COL32(150, 150, 160, 200);
  b.frame();
  ASSERT_GT(vertices_of_colour(kSpeed), 100);  // the speed line (and its legend swatch)
  auto click_entry = [&](const char* key) {
    const auto r = b.wb.drawn.items.at(key);
    b.click(0, ImVec2(0.5f * (r[0] + r[2]), 0.5f * (r[1] + r[3])));
    b.frame();
  };
  click_entry("plot legend speed");
  EXPECT_EQ(b.wb.view.plot_hidden, render::series_bit(render::PlotSeries::speed));
  EXPECT_EQ(vertices_of_colour(kSpeed), 0);                  // the line is gone, the swatch dimmed
  EXPECT_TRUE(b.wb.drawn.items.count("plot legend speed"));  // the entry stays
  EXPECT_TRUE(b.wb.view.show_speed);  // the checkbox (saved in the session) is not the legend's
  // The threshold too: its line and label go; the view and the document stay.
  const ImU32 limit = gui::theme_colors(b.wb.ui.theme).plot_limit;
  ASSERT_GT(vertices_of_colour(limit), 0);
  click_entry("plot legend threshold");
  EXPECT_EQ(vertices_of_colour(limit), 0);
  EXPECT_TRUE(b.wb.view.plot.full());
  // Shown again with a second click.
  click_entry("plot legend speed");
  EXPECT_GT(vertices_of_colour(kSpeed), 100);
  EXPECT_EQ(b.wb.view.plot_hidden, render::series_bit(render::PlotSeries::threshold));
  EXPECT_EQ(b.wb.doc.revision(), revision);
  EXPECT_FALSE(b.wb.doc.dirty());
  EXPECT_FALSE(b.wb.doc.can_undo());
}

TEST(PlotLegend, ExportsWhatIsShownPngWithoutTheHiddenCsvWithAllColumns) {
  gui::Workbench wb;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("gaittrust_plot_hidden_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  auto export_as = [&](const std::string& name, gui::action::PlotExportFormat f) {
    const std::string path = (dir / name).string();
    wb.actions.push(gui::action::ExportPlot{path, f, PlotView{}});
    wb.apply_actions(gui::Workbench::OnError::rethrow);
    return slurp(path);
  };
  const std::string png = export_as("all.png", gui::action::PlotExportFormat::png);
  const std::string csv = export_as("all.csv", gui::action::PlotExportFormat::csv);
  wb.view.plot_hidden = render::series_bit(render::PlotSeries::speed);
  EXPECT_NE(export_as("hidden.png", gui::action::PlotExportFormat::png), png);
  // The CSV keeps its columns whatever the legend hides (docs/user-guide.md, section 3).
  EXPECT_EQ(export_as("hidden.csv", gui::action::PlotExportFormat::csv), csv);
  // A figure's legend leaves a hidden series out, and draws nothing of it.
  LonePlot p;
  render::DeviationPlotInput in;
  in.curve = &wb.curve;
  in.trust = &wb.table;
  in.minima = &wb.minima;
  p.draw(in, {0.0, 14.0, PlotView{}, render::series_bit(render::PlotSeries::speed)},
         ImVec2(600, 300), 1.0f, false);
  for (int e = 0; e < p.change.legend_count; ++e) {
    EXPECT_NE(p.change.legend_series[e], render::PlotSeries::speed);
  }
  EXPECT_EQ(vertices_of_colour(IM_COL32(150, 150, 160, 200)), 0);
}

namespace {

// A curve with three minima close together (phases 0.30, 0.32, 0.34) just above a threshold,
// and one far away: their labels, drawn where they used to be, overlapped each other and the
// threshold's.
DeviationCurve close_minima_curve() {
  DeviationCurve c;
  c.samples = 1000;
  c.deviation_deg.resize(1000);
  for (int i = 0; i < c.samples; ++i) {
    const double p = c.phase(i);
    c.deviation_deg[i] = 40.0 - 25.0 * std::exp(-std::pow((p - 0.32) / 0.05, 2.0)) +
                         1.5 * std::cos(2.0 * M_PI * (p - 0.30) / 0.02) *
                             std::exp(-std::pow((p - 0.32) / 0.03, 2.0)) -
                         30.0 * std::exp(-std::pow((p - 0.8) / 0.05, 2.0));
  }
  return c;
}

void expect_disjoint_inside(const render::DeviationPlotChange& ch) {
  const render::PlotRect& a = ch.area;
  for (int i = 0; i < ch.label_count; ++i) {
    const render::PlotRect& r = ch.label_rects[i];
    EXPECT_GE(r.min.x, a.min.x) << i;
    EXPECT_LE(r.max.x, a.max.x) << i;
    EXPECT_GE(r.min.y, a.min.y) << i;
    EXPECT_LE(r.max.y, a.max.y) << i;
    for (int j = i + 1; j < ch.label_count; ++j) {
      EXPECT_FALSE(r.overlaps(ch.label_rects[j]))
          << "labels " << i << " and " << j << ": (" << r.min.x << ", " << r.min.y << ")-("
          << r.max.x << ", " << r.max.y << ") and (" << ch.label_rects[j].min.x << ", "
          << ch.label_rects[j].min.y << ")";
    }
  }
}

}  // namespace

TEST(PlotLabels, CloseMinimaAndTheThresholdLabelNeverOverlap) {
  const DeviationCurve c = close_minima_curve();
  const auto minima = local_minima(c);
  ASSERT_GE(minima.size(), 3u);
  for (const float scale : {1.0f, 1.5f}) {
    for (const double threshold : {14.0, 17.0, 39.0}) {
      SCOPED_TRACE(testing::Message() << "scale " << scale << ", threshold " << threshold);
      LonePlot p;
      render::DeviationPlotInput in;
      in.curve = &c;
      in.minima = &minima;
      p.draw(in, {0.0, threshold, PlotView{}}, ImVec2(600, 320), scale);
      // The threshold's label and at least two minima's; any dropped keep their dots.
      EXPECT_GE(p.change.label_count, 3);
      EXPECT_EQ(p.change.label_count + p.change.labels_dropped,
                static_cast<int>(minima.size()) + 1);
      expect_disjoint_inside(p.change);
    }
  }
}

TEST(PlotLabels, SidewindZoomedMinimumLabelClearsTheThresholdLabel) {
  // Sidewind's minimum at 0.35 lies 0.8 deg above its 14.36 deg threshold: zoomed so the minimum
  // is near the plot's left end, its label was drawn over the threshold's.
  gui::Workbench wb;
  wb.recompute();
  LonePlot p;
  render::DeviationPlotInput in;
  in.curve = &wb.curve;
  in.trust = &wb.table;
  in.minima = &wb.minima;
  p.draw(in, {0.0, wb.doc.rule().threshold_deg, PlotView{0.33, 0.6, 0.0, 1.0}}, ImVec2(540, 330));
  EXPECT_GE(p.change.label_count, 2);
  expect_disjoint_inside(p.change);
}

TEST(PlotLabels, LinesAndMarkersScrolledOffTheYRangeDrawNoLabelAtTheEdge) {
  // Before the fix, the threshold's label (and a minimum's) stayed at the top or bottom edge of a
  // plot panned above or below them.
  gui::Workbench wb;
  wb.recompute();
  LonePlot p;
  render::DeviationPlotInput in;
  in.curve = &wb.curve;
  in.minima = &wb.minima;
  const double threshold = wb.doc.rule().threshold_deg;
  p.draw(in, {0.0, threshold, PlotView{}}, ImVec2(540, 330));
  ASSERT_GE(p.change.label_count, 2);  // in view: the threshold's and the minima's
  const double top = deviation_top_deg(wb.curve);
  double lowest = top;
  for (const auto& m : wb.minima) lowest = std::min(lowest, m.deviation_deg);
  ASSERT_LT(threshold, 0.8 * top);
  ASSERT_LT(lowest, 0.8 * top);
  // Panned above both, then below both (the deviation axis' fraction of its full range).
  p.draw(in, {0.0, threshold, PlotView{0.0, 1.0, 0.8, 1.0}}, ImVec2(540, 330));
  EXPECT_EQ(p.change.label_count, 0);
  const double below = std::min(threshold, lowest) / top * 0.9;
  p.draw(in, {0.0, threshold, PlotView{0.0, 1.0, 0.0, below}}, ImVec2(540, 330));
  EXPECT_EQ(p.change.label_count, 0);
}

TEST(PlotExport, PngFollowsTheLightTheme) {
  // Before the fix the exported plot was always drawn in the dark style.
  gui::Workbench wb;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("gaittrust_plot_theme_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  auto luminance_at = [&](const std::string& path, double fx, double fy) {
    int w = 0, h = 0, n = 0;
    unsigned char* px = stbi_load(path.c_str(), &w, &h, &n, 4);
    EXPECT_NE(px, nullptr) << path;
    if (!px) {
      return -1.0;
    }
    const unsigned char* q = px + (static_cast<long>(fy * h) * w + static_cast<long>(fx * w)) * 4;
    const double l = (0.2126 * q[0] + 0.7152 * q[1] + 0.0722 * q[2]) / 255.0;
    stbi_image_free(px);
    return l;
  };
  for (const gui::Theme theme : {gui::Theme::light, gui::Theme::dark}) {
    wb.ui.theme = theme;
    const std::string path =
        (dir / (theme == gui::Theme::light ? "light.png" : "dark.png")).string();
    wb.actions.push(gui::action::ExportPlot{path, gui::action::PlotExportFormat::png, PlotView{}});
    wb.apply_actions(gui::Workbench::OnError::rethrow);
    // The window's background (top-left corner, beside the axis label) and the plot area's
    // frame at its top right above the curves (the deviation axis ends 10 % above the curve).
    for (const auto& [fx, fy] : {std::pair{0.995, 0.01}, std::pair{0.52, 0.1}}) {
      const double l = luminance_at(path, fx, fy);
      if (theme == gui::Theme::light) {
        EXPECT_GT(l, 0.8) << path << " at " << fx << ", " << fy;
      } else {
        EXPECT_LT(l, 0.25) << path << " at " << fx << ", " << fy;
      }
    }
  }
}
