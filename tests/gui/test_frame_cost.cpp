// What keeps a frame cheap on llvmpipe (docs/performance.md): panels without a background where
// nothing lies below them and not drawn where another covers them, opaque view backgrounds
// handed to the window's clear, pose axes skipped under their markers, the frame statistics, and
// the autosave that lets an idle window sleep. Headless ImGui (no window, no GL).
#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gaittrust/error.hpp>
#include <gaittrust/render/opaque_fill.hpp>
#include <gaittrust/render/pose_graph_view.hpp>
#include <gaittrust/render/software_rasterizer.hpp>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "gui/panel_cover.hpp"
#include "gui/scripted_run.hpp"
#include "gui/session.hpp"
#include "gui/workbench.hpp"
#include "headless_imgui.hpp"

using namespace gaittrust;

namespace {

using Context = headless::HeadlessImGui;

struct Box {
  const char* name;
  ImVec2 pos, size;
};

// One frame of windows, back to front in the given order (each begun after the last, so in
// front of it on their first frame); returns each window's flags as planned by `cover`.
std::vector<ImGuiWindowFlags> frame_of(gui::PanelCover& cover, const std::vector<Box>& boxes) {
  ImGui::NewFrame();
  std::vector<std::string> names;
  for (const Box& b : boxes) {
    names.emplace_back(b.name);
  }
  cover.plan(names);
  std::vector<ImGuiWindowFlags> flags;
  for (const Box& b : boxes) {
    flags.push_back(cover.background_flags(b.name));
    if (cover.hidden(b.name)) {
      continue;
    }
    ImGui::SetNextWindowPos(b.pos);
    ImGui::SetNextWindowSize(b.size);
    ImGui::Begin(b.name, nullptr, flags.back());
    ImGui::End();
  }
  ImGui::Render();
  return flags;
}

}  // namespace

TEST(PanelCover, BackgroundsOnlyWhereAPanelLiesBelow) {
  Context imgui;
  gui::PanelCover cover;
  // A and B tiled edge to edge; C in front of B, overlapping it.
  const std::vector<Box> boxes{
      {"A", {0, 0}, {100, 100}}, {"B", {100, 0}, {100, 100}}, {"C", {150, 50}, {100, 100}}};
  // The first frame knows no rectangles yet: every panel keeps its background.
  for (ImGuiWindowFlags f : frame_of(cover, boxes)) {
    EXPECT_EQ(f, 0);
  }
  for (int i = 0; i < 3; ++i) {
    const auto f = frame_of(cover, boxes);
    EXPECT_EQ(f[0], ImGuiWindowFlags_NoBackground);
    EXPECT_EQ(f[1], ImGuiWindowFlags_NoBackground);  // C is in front of it, not below
    EXPECT_EQ(f[2], 0);                              // B is below it
  }
}

TEST(PanelCover, APanelCoveredCompletelyIsNotDrawnAndStaysSo) {
  Context imgui;
  gui::PanelCover cover;
  const std::vector<Box> boxes{{"under", {100, 100}, {200, 200}},
                               {"over", {50, 50}, {400, 400}},
                               {"beside", {500, 0}, {100, 100}}};
  frame_of(cover, boxes);
  for (int i = 0; i < 4; ++i) {  // every frame, not every other one
    const auto f = frame_of(cover, boxes);
    EXPECT_TRUE(cover.hidden("under")) << "frame " << i;
    EXPECT_FALSE(cover.hidden("over"));
    EXPECT_FALSE(cover.hidden("beside"));
    // Below "over" only the hidden panel: no background needed.
    EXPECT_EQ(f[1], ImGuiWindowFlags_NoBackground);
  }
  // Moved so that it covers only part of it: drawn again, and "over" needs its background.
  const std::vector<Box> moved{{"under", {100, 100}, {200, 200}},
                               {"over", {150, 50}, {400, 400}},
                               {"beside", {600, 0}, {100, 100}}};
  frame_of(cover, moved);
  const auto f = frame_of(cover, moved);
  EXPECT_FALSE(cover.hidden("under"));
  EXPECT_EQ(f[0], ImGuiWindowFlags_NoBackground);
  EXPECT_EQ(f[1], 0);
}

TEST(PanelCover, TheWorkbenchLayoutNeedsNoPanelBackgroundAndHidesWhatReplayCovers) {
  Context imgui;
  gui::Workbench wb;
  auto frame = [&] { imgui.frame(wb, 0.0); };
  auto window = [](const char* name) { return ImGui::FindWindowByName(name); };
  frame();
  frame();
  for (const char* name : {"###gait", "3D view", "Deviation", "Trust"}) {
    ASSERT_NE(window(name), nullptr) << name;
    EXPECT_TRUE(window(name)->Flags & ImGuiWindowFlags_NoBackground) << name;
    EXPECT_TRUE(window(name)->Active) << name;
  }
  // The replay panel (its default place) covers the 3D view, the plot and the Trust panel.
  wb.replay.open = true;
  frame();
  frame();
  frame();
  EXPECT_TRUE(window("Replay")->Active);
  EXPECT_TRUE(window("Replay")->Flags & ImGuiWindowFlags_NoBackground);
  EXPECT_TRUE(window("###gait")->Active);
  for (const char* name : {"3D view", "Deviation", "Trust"}) {
    EXPECT_FALSE(window(name)->Active) << name;
  }
  wb.replay.open = false;
  frame();
  frame();
  for (const char* name : {"3D view", "Deviation", "Trust"}) {
    EXPECT_TRUE(window(name)->Active) << name;
  }
}

TEST(OpaqueFill, BlendOverIsTheBlendOfTheTwoColours) {
  const ImU32 below = IM_COL32(10, 20, 30, 255);
  EXPECT_EQ(render::blend_over(IM_COL32(200, 100, 50, 255), below), IM_COL32(200, 100, 50, 255));
  EXPECT_EQ(render::blend_over(IM_COL32(200, 100, 50, 0), below), below);
  // 138/255 of the top (ImGui's dark frame colour's alpha), rounded as 8-bit blending does.
  const ImU32 c = render::blend_over(IM_COL32(41, 74, 122, 138), IM_COL32(15, 15, 15, 240));
  EXPECT_EQ(c, IM_COL32(29, 47, 73, 255));
  for (int shift : {IM_COL32_R_SHIFT, IM_COL32_G_SHIFT, IM_COL32_B_SHIFT}) {
    const double t = (IM_COL32(41, 74, 122, 0) >> shift) & 0xFF;
    const double expected = (t * 138 + 15 * (255 - 138)) / 255.0;
    EXPECT_NEAR(static_cast<double>((c >> shift) & 0xFF), expected, 0.5);
  }
}

namespace {
int g_hook_calls = 0;
void counting_hook(ImDrawList*, ImVec2, ImVec2, ImU32 color) {
  ++g_hook_calls;
  EXPECT_EQ(color >> IM_COL32_A_SHIFT, 255u);
}
}  // namespace

TEST(OpaqueFill, GoesToTheContextsHookElseIsARectangle) {
  Context imgui;
  ImGui::NewFrame();
  ImGui::Begin("w");
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const int vertices = dl->VtxBuffer.Size;
  render::fill_opaque(dl, ImVec2(10, 10), ImVec2(50, 50), IM_COL32(1, 2, 3, 100));
  EXPECT_EQ(dl->VtxBuffer.Size, vertices + 4);
  EXPECT_EQ(dl->VtxBuffer.back().col, IM_COL32(1, 2, 3, 255));  // drawn with full alpha
  render::set_opaque_fill_hook(ImGui::GetCurrentContext(), counting_hook);
  render::fill_opaque(dl, ImVec2(10, 10), ImVec2(50, 50), IM_COL32(1, 2, 3, 100));
  EXPECT_EQ(g_hook_calls, 1);
  EXPECT_EQ(dl->VtxBuffer.Size, vertices + 4);
  ImGui::End();
  ImGui::Render();
  {
    // Another context (a figure rendered in software) does not see the window's hook.
    Context other;
    ImGui::NewFrame();
    ImGui::Begin("figure");
    render::fill_opaque(ImGui::GetWindowDrawList(), ImVec2(0, 0), ImVec2(5, 5), 0);
    ImGui::End();
    ImGui::Render();
  }
  EXPECT_EQ(g_hook_calls, 1);
  render::set_opaque_fill_hook(nullptr, nullptr);
}

TEST(PoseGraphView, AxesUnderTheirMarkersAreNotDrawn) {
  Context imgui;
  Trajectory t;
  for (int i = 0; i < 200; ++i) {
    StampedPose p;
    p.timestamp_s = i;
    p.position = Eigen::Vector3d(0.05 * i, std::sin(0.05 * i), 0.0);
    t.poses.push_back(p);
  }
  const std::vector<ImU32> colors(t.poses.size(), IM_COL32(0, 255, 0, 255));
  const render::SceneBounds bounds = render::bounds_of({&t});
  auto draw = [&](double axis_length_m, bool markers) {
    render::PoseGraphLayer layer;
    layer.poses = &t;
    layer.marker_colors = markers ? &colors : nullptr;
    render::OrbitCamera camera;
    camera.top();
    ImGui::NewFrame();
    ImGui::Begin("view");
    const auto stats = render::draw_pose_graph_view("##v", ImVec2(500, 400), {layer}, bounds,
                                                    axis_length_m, camera, {}, false);
    ImGui::End();
    ImGui::Render();
    return stats;
  };
  // About 45 px a metre here: 1 cm axes are half a pixel, inside the 2.5 px half-width marker.
  const auto small = draw(0.01, true);
  EXPECT_EQ(small.axes_drawn, 0u);
  EXPECT_GT(small.markers_drawn, 100u);
  EXPECT_GT(draw(0.01, false).axes_drawn, 100u);  // no marker to hide them
  EXPECT_GT(draw(0.3, true).axes_drawn, 10u);     // longer than the marker: drawn
}

TEST(ScriptedRun, FrameStatsGiveMediansOfEveryPart) {
  const auto path = std::filesystem::temp_directory_path() / "gaittrust_frame_stats_test.json";
  gui::ScriptOptions opt;
  opt.frame_stats = path.string();
  opt.frames = 30;
  gui::Workbench wb;
  gui::ScriptedRun run(opt, wb);
  bool done = false;
  for (int i = 0; i < 30; ++i) {
    gui::FrameSample s;
    // The first 10 frames are skipped: make them stand out.
    const double v = i < 10 ? 1000.0 : i - 9;  // 1..20 after them
    s.frame_ms = v;
    s.cpu_ms = v / 10;
    s.render_ms = 2 * v;
    s.finish_ms = 3 * v;
    s.process_cpu_ms = 4 * v;
    s.minor_faults = static_cast<long>(5 * v);
    s.covered_px = static_cast<long>(6 * v);
    s.draw_cmds = static_cast<int>(v);
    s.vertices = static_cast<int>(7 * v);
    s.indices = static_cast<int>(8 * v);
    done = run.after_frame(s, [](const std::string&) {});
  }
  EXPECT_TRUE(done);
  run.write_frame_stats(1280, 800);
  std::ifstream in(path);
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["frames"], 20);
  EXPECT_DOUBLE_EQ(j["median_ms"].get<double>(), 11.0);  // the upper median of 1..20
  EXPECT_DOUBLE_EQ(j["p95_ms"].get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(j["cpu_median_ms"].get<double>(), 1.1);
  EXPECT_DOUBLE_EQ(j["render_median_ms"].get<double>(), 22.0);
  EXPECT_DOUBLE_EQ(j["finish_median_ms"].get<double>(), 33.0);
  EXPECT_DOUBLE_EQ(j["process_cpu_median_ms"].get<double>(), 44.0);
  EXPECT_EQ(j["minor_faults_median"], 55);
  EXPECT_EQ(j["covered_px_median"], 66);
  EXPECT_EQ(j["draw_cmds_median"], 11);
  EXPECT_EQ(j["vertices_median"], 77);
  EXPECT_EQ(j["indices_median"], 88);
  EXPECT_EQ(j["width"], 1280);
  std::filesystem::remove(path);
}

TEST(Session, AutosaveIsDueOnlyAfterAFrameRan) {
  // The idle window sleeps until due_in_s: forever when no frame ran since the last comparison,
  // else until a second after it, when the change (if any) is written.
  const auto dir = std::filesystem::temp_directory_path() / "gaittrust_autosave_due_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "last.session.json").string();
  gui::Workbench wb;
  gui::SessionAutosave autosave(path);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(autosave.due_in_s(0.0), inf);
  autosave.after_frame(wb, 10.0);  // the first frame writes at once
  ASSERT_TRUE(std::filesystem::exists(path));
  EXPECT_EQ(autosave.due_in_s(10.0), inf);
  wb.view.camera.yaw_deg = 33.0;
  autosave.after_frame(wb, 10.25);  // too soon: pending
  EXPECT_DOUBLE_EQ(autosave.due_in_s(10.25), 0.75);
  EXPECT_NE(io::read_session_file(path).view.camera.yaw_deg, 33.0);
  EXPECT_DOUBLE_EQ(autosave.due_in_s(12.0), 0.0);
  autosave.after_frame(wb, 11.0);  // what the woken loop calls
  EXPECT_EQ(io::read_session_file(path).view.camera.yaw_deg, 33.0);
  EXPECT_EQ(autosave.due_in_s(11.0), inf);
  EXPECT_EQ(gui::SessionAutosave("").due_in_s(0.0), inf);  // no session: nothing ever due
  std::filesystem::remove_all(dir);
}

TEST(ScriptedRun, DragMovesTheReplayTimeline) {
  gui::ScriptOptions opt;
  opt.drag = "replay.timeline=0.2:1";
  gui::Workbench wb;
  gui::ScriptedRun run(opt, wb);
  EXPECT_DOUBLE_EQ(wb.replay.timeline, 0.2);
  const long long revision = wb.doc.revision();
  for (int i = 0; i < 30; ++i) {
    run.before_frame(i / 60.0);
    run.after_frame({}, [](const std::string&) {});
  }
  EXPECT_DOUBLE_EQ(wb.replay.timeline, 0.2 + 0.8 * (0.5 - 0.5 * std::cos(29 * 0.05)));
  EXPECT_EQ(wb.doc.revision(), revision);  // a view value: no edit, no undo step
  EXPECT_TRUE(wb.actions.empty());
  for (const char* bad : {"replay.timeline=-0.1:1", "replay.timeline=0:1.5"}) {
    opt.drag = bad;
    gui::Workbench other;
    try {
      gui::ScriptedRun r(opt, other);
      ADD_FAILURE() << bad << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("--drag", 0), 0u) << e.what();
    }
  }
}

namespace {

// The pixels the untextured (solid) triangles of the window's draw list cover, overlaps counted
// each time: what llvmpipe's fragment shader pays for them.
double solid_area_px(const char* window_name) {
  const ImGuiWindow* w = ImGui::FindWindowByName(window_name);
  if (!w || !w->DrawList) {
    return -1.0;
  }
  const ImVec2 white = ImGui::GetIO().Fonts->TexUvWhitePixel;
  const ImDrawList& list = *w->DrawList;
  double area = 0.0;
  for (const ImDrawCmd& cmd : list.CmdBuffer) {
    for (unsigned e = 0; !cmd.UserCallback && e + 2 < cmd.ElemCount; e += 3) {
      const ImDrawIdx* idx = list.IdxBuffer.Data + cmd.IdxOffset + e;
      const ImDrawVert* v = list.VtxBuffer.Data + cmd.VtxOffset;
      if (v[idx[0]].uv.x != white.x || v[idx[0]].uv.y != white.y) {
        continue;
      }
      const ImVec2 a = v[idx[0]].pos, b = v[idx[1]].pos, c = v[idx[2]].pos;
      area += 0.5 * std::fabs((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
    }
  }
  return area;
}

double window_area_px(const char* window_name) {
  const ImGuiWindow* w = ImGui::FindWindowByName(window_name);
  return w ? static_cast<double>(w->Size.x) * w->Size.y : -1.0;
}

}  // namespace

TEST(FrameCost, TheMenuAndStatusBarsPayTheirPixelsOnceAndOnlyWhereNeeded) {
  Context imgui;
  gui::Workbench wb;
  for (int i = 0; i < 3; ++i) {
    imgui.frame(wb, 0.0);
  }
  // The menu bar's colour covers its window: no window background under it as well (it was
  // drawn twice, 2x the bar's area).
  const double menu = window_area_px("##MainMenuBar");
  ASSERT_GT(menu, 0.0);
  EXPECT_LE(solid_area_px("##MainMenuBar"), 1.05 * menu);
  // The status bar lies over nothing but the frame's clear colour: no background of its own.
  const double status = window_area_px("##status");
  ASSERT_GT(status, 0.0);
  EXPECT_LT(solid_area_px("##status"), 0.1 * status);
  // A panel moved under it (the status bar brought in front of it): its background is drawn
  // again, or the panel would show through the text.
  ImGuiWindow* status_window = ImGui::FindWindowByName("##status");
  ImGui::SetWindowPos("Trust", ImVec2(900, status_window->Pos.y - 100.0f));
  ImGui::BringWindowToDisplayFront(status_window);
  for (int i = 0; i < 3; ++i) {
    imgui.frame(wb, 0.0);
  }
  ASSERT_TRUE(ImGui::FindWindowByName("Trust")->Active);
  EXPECT_GE(solid_area_px("##status"), 0.9 * status);
}

TEST(PoseGraphView, WhatNewerMarkersCoverIsLeftOutAndThePictureIsTheSame) {
  Context imgui;
  // Eight loops over the same ellipse, drifting a little: most markers lie under newer ones.
  Trajectory t;
  for (int i = 0; i < 4000; ++i) {
    StampedPose p;
    p.timestamp_s = i;
    const double a = 2.0 * M_PI * i / 500.0;
    p.position =
        Eigen::Vector3d(std::cos(a) + 0.0004 * i, 0.6 * std::sin(a), 0.02 * std::sin(3 * a));
    p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()));
    t.poses.push_back(p);
  }
  std::vector<ImU32> colors;
  for (std::size_t i = 0; i < t.poses.size(); ++i) {
    colors.push_back(IM_COL32(40 + i % 200, 255 - i % 180, 90 + (i * 7) % 160, 255));
  }
  Trajectory kept;
  std::vector<ImU32> kept_colors;
  std::vector<std::pair<std::size_t, std::size_t>> edges, kept_edges;
  for (std::size_t i = 0; i < t.poses.size(); ++i) {
    if (i > 0) {
      edges.emplace_back(i - 1, i);
    }
    if (i % 7 < 2) {
      kept.poses.push_back(t.poses[i]);
      kept_colors.push_back(IM_COL32(255, 255, 255, 255));
      if (kept.poses.size() > 1) {
        kept_edges.emplace_back(kept.poses.size() - 2, kept.poses.size() - 1);
      }
    }
  }
  const render::SceneBounds bounds = render::bounds_of({&t});
  ImGuiIO& io = ImGui::GetIO();
  io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;  // more than 2^16 vertices
  unsigned char* font = nullptr;
  int font_w = 0, font_h = 0;
  io.Fonts->GetTexDataAsRGBA32(&font, &font_w, &font_h);
  auto draw = [&](bool hide_covered, render::PoseGraphViewStats& stats) {
    render::PoseGraphLayer faded, bright;
    faded.poses = &t;
    faded.edges = &edges;
    faded.marker_colors = &colors;
    faded.alpha = 0.3f;
    bright.poses = &kept;
    bright.edges = &kept_edges;
    bright.marker_colors = &kept_colors;
    bright.highlight = kept.poses.size() - 1;
    render::OrbitCamera camera;  // the default orbit: a slanted view
    render::PoseGraphViewStyle style;
    style.hide_covered = hide_covered;
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(640, 480));
    ImGui::Begin("view", nullptr, ImGuiWindowFlags_NoDecoration);
    stats = render::draw_pose_graph_view("##v", ImVec2(600, 440), {faded, bright}, bounds, 0.02,
                                         camera, style, false);
    ImGui::End();
    ImGui::Render();
    render::RgbaImage image;
    image.width = 640;
    image.height = 480;
    render::rasterize(*ImGui::GetDrawData(), font, font_w, font_h, ImVec4(0, 0, 0, 1), image);
    return std::make_pair(image, ImGui::GetDrawData()->TotalVtxCount);
  };
  render::PoseGraphViewStats all_stats, shown_stats;
  const auto [all, all_vertices] = draw(false, all_stats);
  const auto [shown, shown_vertices] = draw(true, shown_stats);
  ASSERT_EQ(all.pixels.size(), shown.pixels.size());
  long differing = 0, lit = 0;
  for (std::size_t i = 0; i < all.pixels.size(); i += 4) {
    bool same = true;
    for (int c = 0; c < 3; ++c) {
      same = same && std::abs(int(all.pixels[i + c]) - int(shown.pixels[i + c])) <= 1;
    }
    differing += !same;
    lit += all.pixels[i] + all.pixels[i + 1] + all.pixels[i + 2] > 200;
  }
  EXPECT_GT(lit, 20000);  // the loops fill much of the view
  EXPECT_EQ(differing, 0);
  EXPECT_LT(shown_vertices, all_vertices / 2) << all_vertices;
  EXPECT_LT(shown_stats.markers_drawn, 0.7 * all_stats.markers_drawn);
  EXPECT_LT(shown_stats.edges_drawn, all_stats.edges_drawn / 2);
}
