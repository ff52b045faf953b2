// The deviation plot's zoom, pan, double click and export, headless: mouse input into a
// real ImGui context drives the same code the window runs; exports go through the action queue.
#include <gtest/gtest.h>
#include <imgui.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <gaittrust/io/curve_csv.hpp>
#include <gaittrust/render/deviation_plot.hpp>
#include <gaittrust/render/plot_widget.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "gui/workbench.hpp"
#include "headless_imgui.hpp"

using namespace gaittrust;
using gaittrust::test_support::HeadlessImGui;
using render::PlotView;

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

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
