// The replay view's camera, headless: Fit frames what is shown (a 15 cm run in a 5 m map, the maps
// hidden, fills the view), and the wheel zooms about the pointer. Mouse input goes into a
// headless ImGui context, one frame at a time, as ImGui 1.86 reads it.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <gaittrust/io/simulation_report_file.hpp>
#include <gaittrust/render/orbit_camera.hpp>
#include <string>

#include "../support/scratch_files.hpp"
#include "gui/workbench.hpp"
#include "headless_imgui.hpp"

using namespace gaittrust;
using gaittrust::headless::HeadlessImGui;

namespace {

// A `gaittrust simulate` folder: both runs 15 cm long, a map of points spread over 5 m.
std::filesystem::path small_run_in_a_large_map() {
  const auto dir = ::test_support::fresh_dir("replay_view_sim");
  const SimulationFolder folder{dir};
  auto write = [&](const std::filesystem::path& p, const std::string& text) {
    std::ofstream(p) << text;
  };
  std::string gt = "# timestamp tx ty tz qx qy qz qw\n", phase = "timestamp_s,phase\n";
  std::string run;
  for (int i = 0; i <= 15; ++i) {
    const std::string t = std::to_string(i / 10.0), x = std::to_string(i / 100.0);
    const std::string y = std::to_string((i % 3) / 200.0);
    gt += t + " " + x + " " + y + " 0 0 0 0 1\n";
    run += t + " " + x + " " + y + " 0 0 0 0 1\n";
    phase += t + "," + std::to_string((i % 10) / 10.0) + "\n";
  }
  SimulationReport report;
  write(folder.report(), io::format_simulation_report(report));
  write(folder.groundtruth(), gt);
  write(folder.phase_log(), phase);
  write(folder.trajectory(SimulationRun::unfiltered), run);
  write(folder.trajectory(SimulationRun::filtered), run);
  write(folder.map(SimulationRun::filtered),
        "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
        "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
        "end_header\n-2.5 -2.5 0 255 0 0\n2.5 2.5 1 0 255 0\n");
  return dir;
}

struct ReplayBench {
  HeadlessImGui imgui;
  gui::Workbench wb;
  double t = 0.0;
  explicit ReplayBench(const std::filesystem::path& input) {
    wb.actions.push(gui::action::OpenReplay{input.string(), "", ""});
    for (int i = 0; i < 4; ++i) {
      frame();  // loaded, then the layout settles
    }
  }
  void frame() { imgui.frame(wb, t += 0.1); }
  std::array<float, 4> item(const std::string& name) const { return wb.drawn.items.at(name); }
  static ImVec2 centre(const std::array<float, 4>& r) {
    return ImVec2(0.5f * (r[0] + r[2]), 0.5f * (r[1] + r[3]));
  }
  void hover(ImVec2 p) {
    ImGui::GetIO().MousePos = p;
    frame();
  }
  void click(const std::string& name) {
    ImGuiIO& io = ImGui::GetIO();
    hover(centre(item(name)));
    io.MouseDown[0] = true;
    frame();
    io.MouseDown[0] = false;
    frame();
  }
  // The projection the view drew with (its region, its camera, what it framed).
  render::OrbitProjection projection() const {
    const auto r = item("replay view");
    return render::make_projection(wb.replay.camera, ImVec2(r[0], r[1]),
                                   ImVec2(r[2] - r[0], r[3] - r[1]),
                                   wb.replay.last_framed.extent_m * 1.1);
  }
  ImVec2 on_screen(const Eigen::Vector3d& p) const {
    return projection().project(p - wb.replay.last_framed.centre);
  }
  // How far across the screen the unfiltered run spans (its larger side), in pixels.
  float run_span_px() const {
    float lo_x = 1e9f, hi_x = -1e9f, lo_y = 1e9f, hi_y = -1e9f;
    for (const auto& pose : wb.replay.model().shown_unfiltered().poses) {
      const ImVec2 s = on_screen(pose.position);
      lo_x = std::min(lo_x, s.x);
      hi_x = std::max(hi_x, s.x);
      lo_y = std::min(lo_y, s.y);
      hi_y = std::max(hi_y, s.y);
    }
    return std::max(hi_x - lo_x, hi_y - lo_y);
  }
  float view_side_px() const {
    const auto r = item("replay view");
    return std::min(r[2] - r[0], r[3] - r[1]);
  }
};

}  // namespace

TEST(ReplayView, FitFramesWhatIsShownNotTheHiddenMaps) {
  ReplayBench b(small_run_in_a_large_map());
  ASSERT_TRUE(b.wb.replay.loaded()) << b.wb.status;
  ASSERT_TRUE(b.wb.replay.model().is_simulation());
  // The maps shown: the 5 m map is framed, the run a small part of it.
  EXPECT_GT(b.wb.replay.last_framed.extent_m, 4.0);
  const float with_maps = b.run_span_px();
  EXPECT_LT(with_maps, 0.1f * b.view_side_px());
  // Maps off (the checkbox), Fit: the 15 cm run fills most of the view (it was a dot of ~5 px).
  b.click("replay maps");
  b.click("replay Fit");
  b.frame();
  EXPECT_NEAR(b.wb.replay.last_framed.extent_m, 0.15, 0.01);
  EXPECT_GT(b.run_span_px(), 0.6f * b.view_side_px())
      << "span " << b.run_span_px() << " px in a view of " << b.view_side_px() << " px";
  // Maps on again and Fit: the map framed again.
  b.click("replay maps");
  b.click("replay Fit");
  b.frame();
  EXPECT_GT(b.wb.replay.last_framed.extent_m, 4.0);
}

TEST(ReplayView, WheelZoomKeepsThePointUnderThePointer) {
  ReplayBench b(small_run_in_a_large_map());
  ASSERT_TRUE(b.wb.replay.loaded()) << b.wb.status;
  b.click("replay maps");
  b.click("replay Fit");
  // The pointer on the run's last pose, away from the view's centre.
  const Eigen::Vector3d target = b.wb.replay.model().shown_unfiltered().poses.back().position;
  const ImVec2 at = b.on_screen(target);
  const ImVec2 mid = ReplayBench::centre(b.item("replay view"));
  ASSERT_GT(std::hypot(at.x - mid.x, at.y - mid.y), 50.0f);
  b.hover(at);
  ImGuiIO& io = ImGui::GetIO();
  for (const float notches : {2.0f, 3.0f, -1.0f}) {
    io.MouseWheel = notches;
    b.frame();
    io.MouseWheel = 0.0f;
    b.frame();
    const ImVec2 now = b.on_screen(target);
    EXPECT_NEAR(now.x, at.x, 1.0f) << notches << " notches";
    EXPECT_NEAR(now.y, at.y, 1.0f) << notches << " notches";
  }
  EXPECT_NEAR(b.wb.replay.camera.zoom, std::pow(1.15, 4.0), 1e-9);
}

TEST(OrbitCamera, ZoomAboutKeepsThePointerPointAndItsLimits) {
  // Any point under the pointer stays there, whatever the pan before and the direction.
  render::OrbitCamera cam;
  cam.pan_x = 30.0;
  cam.pan_y = -12.0;
  const ImVec2 min(100, 50), size(400, 300), centre(300, 200), pointer(150, 320);
  const Eigen::Vector3d p = [&]() -> Eigen::Vector3d {
    // The scene point under the pointer: on the view's plane through the origin.
    const auto v = render::make_projection(cam, min, size, 2.0);
    return ((pointer.x - v.centre.x) * v.right - (pointer.y - v.centre.y) * v.up) / v.scale;
  }();
  for (const double notches : {1.0, 4.0, -2.5}) {
    render::zoom_about(cam, centre, pointer, notches);
    const ImVec2 s = render::make_projection(cam, min, size, 2.0).project(p);
    EXPECT_NEAR(s.x, pointer.x, 1e-3);
    EXPECT_NEAR(s.y, pointer.y, 1e-3);
  }
  // At its limit the zoom stops, and so does the pan.
  render::OrbitCamera far;
  render::zoom_about(far, centre, pointer, 1000.0);
  EXPECT_EQ(far.zoom, 50.0);
  const render::OrbitCamera before = far;
  render::zoom_about(far, centre, pointer, 3.0);
  EXPECT_EQ(far.pan_x, before.pan_x);
  EXPECT_EQ(far.pan_y, before.pan_y);
}
