// The workbench's logic without a window: the document's undo/redo and unsaved state, --set
// through the slider path, and whole ImGui frames in a context with no display.
#include <gtest/gtest.h>
#include <imgui.h>

#include <filesystem>
#include <fstream>
#include <gaittrust/error.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/io/simulation_report_file.hpp>
#include <gaittrust/presets.hpp>

#include "gui/document.hpp"
#include "gui/session.hpp"
#include "gui/workbench.hpp"

using namespace gaittrust;
using gaittrust::gui::Document;

TEST(Document, SliderDragIsOneUndoStep) {
  Document doc;
  const double a0 = doc.gait().lateral.amplitude_rad;
  for (int i = 0; i < 20; ++i)
    doc.set_value("lateral.amplitude_rad", 0.5 + 0.01 * i, 10.0 + 0.02 * i);
  EXPECT_DOUBLE_EQ(doc.gait().lateral.amplitude_rad, 0.69);
  doc.set_value("dorsal.amplitude_rad", 0.3, 11.0);  // another key: a new step
  ASSERT_TRUE(doc.undo());
  EXPECT_DOUBLE_EQ(doc.gait().dorsal.amplitude_rad, 0.6);
  ASSERT_TRUE(doc.undo());
  EXPECT_DOUBLE_EQ(doc.gait().lateral.amplitude_rad, a0);
  EXPECT_FALSE(doc.undo());
  ASSERT_TRUE(doc.redo());
  EXPECT_DOUBLE_EQ(doc.gait().lateral.amplitude_rad, 0.69);
}

TEST(Document, EditsApartInTimeAreSeparateSteps) {
  Document doc;
  doc.set_value("lateral.amplitude_rad", 0.5, 1.0);
  doc.set_value("lateral.amplitude_rad", 0.4, 2.0);  // more than kMergeSeconds later
  ASSERT_TRUE(doc.undo());
  EXPECT_DOUBLE_EQ(doc.gait().lateral.amplitude_rad, 0.5);
}

TEST(Document, InvalidValueChangesNothing) {
  Document doc;
  const Gait before = doc.gait();
  EXPECT_THROW(doc.set_value("robot.joints", 1, 0.0), InputError);
  EXPECT_THROW(doc.set_value("rule.threshold_deg", 400, 0.0), InputError);
  EXPECT_THROW(doc.set_value("no.such.key", 1, 0.0), InputError);
  EXPECT_EQ(doc.gait(), before);
  EXPECT_FALSE(doc.can_undo());
}

TEST(Document, DirtyUntilSavedAndOpenClearsHistory) {
  const auto dir = std::filesystem::temp_directory_path() / "gaittrust_doc_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "g.gait.json").string();
  Document doc;
  EXPECT_FALSE(doc.dirty());
  doc.set_value("lateral.amplitude_rad", 0.42, 0.0);
  EXPECT_TRUE(doc.dirty());
  doc.save_as(path);
  EXPECT_FALSE(doc.dirty());
  EXPECT_EQ(io::read_gait_file(path), doc.gait());
  doc.undo();
  EXPECT_TRUE(doc.dirty());  // back to the preset, which differs from the saved file
  doc.open(path);
  EXPECT_FALSE(doc.dirty());
  EXPECT_FALSE(doc.can_undo());
  EXPECT_EQ(doc.recent_files().front(), path);
  EXPECT_THROW(doc.open((dir / "missing.gait.json").string()), InputError);
  EXPECT_DOUBLE_EQ(doc.gait().lateral.amplitude_rad, 0.42);  // a failed open keeps the document
  std::filesystem::remove_all(dir);
}

namespace {

// A headless ImGui context: fonts built, no window, no GL.
struct HeadlessImGui {
  HeadlessImGui() {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(1280, 800);
    io.DeltaTime = 1.0f / 60.0f;
    unsigned char* px = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&px, &w, &h);
  }
  ~HeadlessImGui() { ImGui::DestroyContext(); }
  void frame(gui::Workbench& wb, double t) {
    ImGui::NewFrame();
    wb.frame(t, 1.0 / 60.0);
    ImGui::Render();
  }
};

}  // namespace

TEST(Workbench, FramesRecomputeInTheSameFrame) {
  HeadlessImGui imgui;
  gui::Workbench wb;
  imgui.frame(wb, 0.0);
  const double before = wb.curve.max_deviation_deg();
  wb.doc.set_value("lateral.amplitude_rad", 0.9, 1.0);
  imgui.frame(wb, 1.0);
  EXPECT_NE(wb.curve.max_deviation_deg(), before);
  EXPECT_EQ(wb.table.gait, wb.doc.gait().name);
}

TEST(Workbench, QuitWithUnsavedChangesAsksFirst) {
  HeadlessImGui imgui;
  gui::Workbench wb;
  wb.request_quit();
  EXPECT_TRUE(wb.quit_confirmed());  // nothing to lose
  gui::Workbench dirty;
  dirty.doc.set_value("lateral.amplitude_rad", 0.9, 0.0);
  dirty.request_quit();
  imgui.frame(dirty, 0.0);
  imgui.frame(dirty, 0.1);
  EXPECT_FALSE(dirty.quit_confirmed());
  EXPECT_TRUE(dirty.asking_about_unsaved_changes());
}

TEST(Workbench, OpenWithUnsavedChangesAsksFirst) {
  HeadlessImGui imgui;
  gui::Workbench wb;
  wb.doc.set_value("lateral.amplitude_rad", 0.9, 0.0);
  wb.request_open(GAITTRUST_SOURCE_DIR "/assets/gaits/slither.gait.json");
  imgui.frame(wb, 0.0);
  EXPECT_EQ(wb.doc.gait().name, "sidewind");  // not replaced yet
  EXPECT_DOUBLE_EQ(wb.doc.gait().lateral.amplitude_rad, 0.9);
  EXPECT_TRUE(wb.asking_about_unsaved_changes());
}

TEST(Workbench, PlaybackAdvancesThePhase) {
  HeadlessImGui imgui;
  gui::Workbench wb;
  wb.view.playing = true;
  wb.view.play_speed = 1.0;  // one cycle per second for the default gait
  for (int i = 0; i < 30; ++i) imgui.frame(wb, i / 60.0);
  EXPECT_NEAR(wb.view.phase, 0.5, 1e-9);
}

TEST(Session, RoundTripRestoresGaitRuleAndView) {
  gui::Workbench wb;
  wb.doc.set_value("lateral.amplitude_rad", 0.77, 0.0);
  wb.doc.set_value("rule.kind", 1, 1.0);
  wb.doc.set_value("rule.window", 0.02, 2.0);
  wb.view.phase = 0.3;
  wb.view.camera.yaw_deg = 12;
  const std::string text = gui::format_session(wb);
  gui::Workbench back;
  gui::apply_session(text, "s.session.json", back);
  EXPECT_EQ(back.doc.gait(), wb.doc.gait());
  EXPECT_EQ(back.doc.rule(), wb.doc.rule());
  EXPECT_DOUBLE_EQ(back.view.phase, 0.3);
  EXPECT_DOUBLE_EQ(back.view.camera.yaw_deg, 12);
  EXPECT_THROW(gui::apply_session("{\"format\": \"x\"}", "bad.session.json", back), InputError);
  EXPECT_THROW(gui::apply_session("not json", "bad.session.json", back), InputError);
}

TEST(Workbench, CtrlZUndoesAndCtrlShiftZRedoes) {
  HeadlessImGui imgui;
  ImGuiIO& io = ImGui::GetIO();
  io.KeyMap[ImGuiKey_Z] = 90;  // what the GLFW backend maps: GLFW_KEY_Z
  gui::Workbench wb;
  wb.doc.set_value("lateral.amplitude_rad", 0.9, 0.0);
  imgui.frame(wb, 0.0);
  auto press = [&](bool shift, double t) {
    io.KeyCtrl = true;
    io.KeyShift = shift;
    io.KeysDown[90] = true;
    imgui.frame(wb, t);
    io.KeysDown[90] = false;
    io.KeyCtrl = io.KeyShift = false;
    imgui.frame(wb, t + 0.01);
  };
  press(false, 1.0);
  EXPECT_DOUBLE_EQ(wb.doc.gait().lateral.amplitude_rad, 0.6);
  press(true, 2.0);
  EXPECT_DOUBLE_EQ(wb.doc.gait().lateral.amplitude_rad, 0.9);
}

namespace {

void open_fr1_replay(gui::Workbench& wb) {
  const std::string d = std::string(GAITTRUST_SOURCE_DIR) + "/tests/data/";
  wb.replay.open = true;
  wb.replay.files.input = d + "freiburg1_xyz-rgbdslam.txt";
  wb.replay.files.phase_log = d + "freiburg1_xyz-phase.csv";
  wb.replay.files.groundtruth = d + "freiburg1_xyz-groundtruth.txt";
  wb.recompute();
  wb.replay.load(wb.table, wb.doc.gait().temporal_freq_rad_s);
}

}  // namespace

TEST(ReplayPanel, GatesLiveByTheWorkbenchRule) {
  HeadlessImGui imgui;
  gui::Workbench wb;
  wb.doc.set_value("rule.threshold_deg", 10.0, 0.0);
  open_fr1_replay(wb);
  imgui.frame(wb, 0.0);
  const auto& r = wb.replay.replay();
  EXPECT_EQ(r.unfiltered.poses.poses.size(), 788u);
  // Kept poses are exactly those whose phase the workbench's table trusts.
  std::size_t trusted = 0;
  for (double p : r.phase) trusted += wb.table.evaluate(p) > 0.0;
  EXPECT_EQ(r.filtered.poses.poses.size(), trusted);
  const std::size_t at_10 = trusted;
  // A looser rule in the Trust panel re-gates on the next frame, with no reload.
  wb.doc.set_value("rule.threshold_deg", 25.0, 5.0);
  imgui.frame(wb, 5.0);
  EXPECT_GT(wb.replay.replay().filtered.poses.poses.size(), at_10);
  ASSERT_TRUE(wb.replay.replay().unfiltered.ate.has_value());
  EXPECT_NEAR(wb.replay.replay().unfiltered.ate->summary.rmse_m, 0.013473, 1e-6);
  EXPECT_GT(wb.replay.last_draw.axes_drawn, 0u);
  EXPECT_GT(wb.replay.last_draw.edges_drawn, 0u);
}

TEST(ReplayPanel, BadFileKeepsTheLoadedReplayAndExportWritesTheFilteredPoses) {
  HeadlessImGui imgui;
  gui::Workbench wb;
  open_fr1_replay(wb);
  const std::size_t kept = wb.replay.replay().filtered.poses.poses.size();
  const auto dir = std::filesystem::temp_directory_path() / "gaittrust_replay_panel_test";
  std::filesystem::create_directories(dir);
  const std::string bad = (dir / "bad.tum").string();
  {
    std::ofstream out(bad);
    out << "1 0 0 0 0 0 0 1\n2 0 0 0 0 0 0\n";
  }
  wb.replay.files.input = bad;
  EXPECT_THROW(wb.replay.load(wb.table, 1.0), InputError);
  EXPECT_EQ(wb.replay.replay().filtered.poses.poses.size(), kept);
  const std::string out = (dir / "filtered.tum").string();
  wb.replay.export_filtered(out);
  std::ifstream in(out);
  std::size_t rows = 0;
  for (std::string line; std::getline(in, line);) rows += !line.empty() && line[0] != '#';
  EXPECT_EQ(rows, kept);
}

TEST(Session, RestoresTheReplayPanelWithPathsRelativeToTheSession) {
  // Saved with the session in a folder beside the data, restored from another working directory.
  HeadlessImGui imgui;
  gui::Workbench wb;
  open_fr1_replay(wb);
  wb.replay.layout = gui::ReplayLayout::side_by_side;
  wb.replay.coloring = gui::ReplayColoring::error;
  const std::string dir = std::string(GAITTRUST_SOURCE_DIR) + "/tests";
  const std::string text = gui::format_session(wb, dir);
  EXPECT_NE(text.find("\"data/freiburg1_xyz-rgbdslam.txt\""), std::string::npos) << text;
  gui::Workbench back;
  gui::apply_session(text, dir + "/s.session.json", back);
  ASSERT_TRUE(back.replay.open);
  ASSERT_TRUE(back.replay.loaded()) << back.status;
  EXPECT_EQ(back.replay.layout, gui::ReplayLayout::side_by_side);
  EXPECT_EQ(back.replay.coloring, gui::ReplayColoring::error);
  EXPECT_EQ(back.replay.replay().unfiltered.poses.poses.size(), 788u);
  // Moved data: the session still restores, the panel says why it is empty.
  gui::Workbench moved;
  gui::apply_session(text, "/nonexistent/s.session.json", moved);
  EXPECT_FALSE(moved.replay.loaded());
  EXPECT_NE(moved.status.find("replay not restored"), std::string::npos) << moved.status;
}

TEST(ReplayPanel, OpensASimulationFolderWithBothRuns) {
  // A folder as `gaittrust simulate` writes it (made by hand here): the filtered run has a pose at
  // t = 0.3 that the unfiltered run lost; both are compared as they are, not gated again.
  const auto dir = std::filesystem::temp_directory_path() / "gaittrust_sim_folder_test";
  std::filesystem::create_directories(dir);
  auto write = [&](const char* name, const std::string& text) {
    std::ofstream(dir / name) << text;
  };
  std::string gt = "# timestamp tx ty tz qx qy qz qw\n", phase = "timestamp_s,phase\n";
  for (int i = 0; i < 10; ++i) {
    gt += std::to_string(i / 10.0) + " " + std::to_string(i / 10.0) + " 0 0 0 0 0 1\n";
    phase += std::to_string(i / 10.0) + "," + std::to_string(i / 10.0) + "\n";
  }
  write("report.json", io::format_simulation_report(SimulationReport{}));
  write("groundtruth.tum", gt);
  write("phase.csv", phase);
  write("unfiltered.tum",
        "0 0 0 0 0 0 0 1\n0.1 0.1 0 0 0 0 0 1\n0.2 0.2 0 0 0 0 0 1\n"
        "0.5 0.5 0 0 0 0 0 1\n0.6 0.62 0 0 0 0 0 1\n");
  write("filtered.tum", "0.1 0.1 0 0 0 0 0 1\n0.2 0.2 0 0 0 0 0 1\n0.3 0.3 0 0 0 0 0 1\n");
  HeadlessImGui imgui;
  gui::Workbench wb;
  wb.replay.open = true;
  wb.replay.files.input = dir.string();
  wb.replay.files.use_phase_log = false;  // the folder's phase log is used all the same
  wb.recompute();
  wb.replay.load(wb.table, 1.0);
  imgui.frame(wb, 0.0);
  const Replay& r = wb.replay.replay();
  EXPECT_EQ(r.unfiltered.poses.poses.size(), 5u);
  EXPECT_EQ(r.filtered.poses.poses.size(), 3u);
  EXPECT_EQ(r.kept, (std::vector<std::size_t>{1, 2}));  // t = 0.3 has no unfiltered partner
  EXPECT_NEAR(r.filtered_phase[2], 0.3, 1e-9);
  ASSERT_TRUE(r.filtered.ate.has_value());
  EXPECT_EQ(r.filtered.ate->summary.pairs, 3u);
  EXPECT_NEAR(r.filtered.ate->summary.rmse_m, 0.0, 1e-9);
  EXPECT_GT(r.unfiltered.ate->summary.rmse_m, 0.0);
}
