// The workbench's logic without a window: the document's undo/redo and unsaved state, --set
// through the slider path, and whole ImGui frames in a context with no display.
#include <gtest/gtest.h>
#include <imgui.h>

#include <filesystem>
#include <fstream>
#include <gaittrust/error.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/io/session_file.hpp>
#include <gaittrust/io/simulation_report_file.hpp>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <gaittrust/timing/timing.hpp>

#include "../support/shared_helpers.hpp"
#include "gui/document.hpp"
#include "gui/scripted_run.hpp"
#include "gui/session.hpp"
#include "gui/workbench.hpp"
#include "headless_imgui.hpp"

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

using gaittrust::headless::HeadlessImGui;

TEST(Workbench, FramesRecomputeInTheSameFrame) {
  // An edit queued before frame N (by a widget in frame N-1, a key, --set) is applied at the start
  // of frame N: the curve the plot draws and the table the Trust panel lists in frame N are those
  // of the edited gait, computed independently here. Were the recompute a frame late, frame N
  // would draw the old curve.
  HeadlessImGui imgui;
  gui::Workbench wb;
  imgui.frame(wb, 0.0);
  const double before = wb.drawn.plot_max_deviation_deg;
  EXPECT_EQ(before, wb.curve.max_deviation_deg());
  wb.actions.push(gui::action::SetValue{"lateral.amplitude_rad", 0.9, 1.0, ""});
  EXPECT_EQ(wb.doc.gait().lateral.amplitude_rad, 0.6);  // queued, not applied yet
  imgui.frame(wb, 1.0);
  ASSERT_EQ(wb.doc.gait().lateral.amplitude_rad, 0.9);
  DeviationCurve expected;
  CurveWorkspace ws;
  compute_curve(wb.doc.gait(), wb.doc.rule().samples, ws, expected);
  const TrustTable table = make_trust_table(expected, wb.doc.rule(), wb.doc.gait().name);
  EXPECT_NE(expected.max_deviation_deg(), before);
  EXPECT_EQ(wb.drawn.plot_revision, wb.doc.revision());
  EXPECT_EQ(wb.drawn.plot_max_deviation_deg, expected.max_deviation_deg());
  EXPECT_EQ(wb.drawn.trust_revision, wb.doc.revision());
  EXPECT_EQ(wb.drawn.trust_trusted_fraction, table.trusted_fraction());
  EXPECT_EQ(wb.drawn.view_deviation_deg, evaluate_pose(wb.doc.gait(), wb.view.phase).deviation_deg);
}

TEST(Workbench, QuitWithUnsavedChangesAsksFirst) {
  HeadlessImGui imgui;
  gui::Workbench wb;
  wb.request_quit();
  imgui.frame(wb, 0.0);
  EXPECT_TRUE(wb.quit_confirmed());  // nothing to lose
  gui::Workbench dirty;
  dirty.doc.set_value("lateral.amplitude_rad", 0.9, 0.0);
  dirty.request_quit();
  imgui.frame(dirty, 0.0);
  imgui.frame(dirty, 0.1);
  EXPECT_FALSE(dirty.quit_confirmed());
  EXPECT_TRUE(dirty.asking_about_unsaved_changes());
  // Discarding (the dialog's button queues the answer) quits.
  dirty.actions.push(gui::action::AnswerUnsaved{gui::action::AnswerUnsaved::Choice::discard});
  imgui.frame(dirty, 0.2);
  EXPECT_TRUE(dirty.quit_confirmed());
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

TEST(Workbench, DwellPlaybackTakesTheDwellCycleTime) {
  // Slowed where trusted, one cycle of playback lasts the dwell timing's cycle time exactly, and
  // the phase crosses the trusted intervals dwell_factor times slower than the rest.
  HeadlessImGui imgui;
  gui::Workbench wb;
  imgui.frame(wb, 0.0);
  wb.view.playing = true;
  wb.view.play_speed = 1.0;
  wb.view.dwell_playback = true;
  wb.view.phase = 0.1;
  TimingSettings dwell;
  dwell.mode = TimingMode::dwell;
  dwell.dwell_factor = 3.0;
  dwell.cycles_per_s = 1.0;  // the gait's own rate: a cycle lasts the dwell timing's cycle time
  wb.doc.set_timing(dwell);
  wb.recompute();
  const DwellTiming t = dwell_timing(wb.table, wb.doc.gait().temporal_freq_rad_s, 3.0, 30.0);
  ASSERT_GT(t.cycle_time_s, t.nominal_cycle_time_s);
  const int frames = 97;  // not a divisor of anything in the table
  double now = 0.0;
  for (int i = 0; i < frames; ++i) {
    ImGui::NewFrame();
    wb.frame(now, t.cycle_time_s / frames);
    ImGui::Render();
    now += t.cycle_time_s / frames;
  }
  EXPECT_NEAR(wb.view.phase, 0.1, 1e-9);
  // Inside the first trusted interval, one frame's step is a third of a step outside it.
  auto step_from = [&](double phase) {
    wb.view.phase = phase;
    ImGui::NewFrame();
    wb.frame(now += 0.01, 0.01);
    ImGui::Render();
    return wb.view.phase - phase;
  };
  ASSERT_FALSE(wb.table.intervals.empty());
  const TrustInterval& iv = wb.table.intervals.front();
  ASSERT_EQ(wb.table.evaluate(0.1), 0.0);
  EXPECT_NEAR(step_from(0.1), 0.01, 1e-12);
  EXPECT_NEAR(step_from(iv.begin + 0.25 * iv.width()), 0.01 / 3.0, 1e-12);
}

TEST(Session, RoundTripRestoresGaitRuleAndView) {
  gui::Workbench wb;
  wb.doc.set_value("lateral.amplitude_rad", 0.77, 0.0);
  wb.doc.set_value("rule.kind", 1, 1.0);
  wb.doc.set_value("rule.window", 0.02, 2.0);
  wb.view.phase = 0.3;
  wb.view.camera.yaw_deg = 12;
  const std::string text = io::format_session(gui::session_of(wb));
  gui::Workbench back;
  gui::apply_session(io::parse_session(text, "s.session.json"), "s.session.json", back);
  EXPECT_EQ(back.doc.gait(), wb.doc.gait());
  EXPECT_EQ(back.doc.rule(), wb.doc.rule());
  EXPECT_DOUBLE_EQ(back.view.phase, 0.3);
  EXPECT_DOUBLE_EQ(back.view.camera.yaw_deg, 12);
  EXPECT_EQ(io::parse_session(text, "s.session.json"), gui::session_of(back));
  // Sessions written before the rule's kind was named (0, 1, 2) still read.
  std::string numbered = text;
  const std::string named = "\"kind\": \"window\"";
  ASSERT_NE(numbered.find(named), std::string::npos) << text;
  numbered.replace(numbered.find(named), named.size(), "\"kind\": 1");
  EXPECT_EQ(io::parse_session(numbered, "old.session.json"), io::parse_session(text, "s"));
  EXPECT_THROW(io::parse_session("{\"format\": \"x\"}", "bad.session.json"), InputError);
  EXPECT_THROW(io::parse_session("not json", "bad.session.json"), InputError);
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
    io.KeysDown[90] = true;  // the shortcut queues the action; the next frame applies it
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

using test_support::slurp;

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
  const std::string text = io::format_session(gui::session_of(wb, dir));
  EXPECT_NE(text.find("\"data/freiburg1_xyz-rgbdslam.txt\""), std::string::npos) << text;
  gui::Workbench back;
  gui::apply_session(io::parse_session(text, "s"), dir + "/s.session.json", back);
  ASSERT_TRUE(back.replay.open);
  ASSERT_TRUE(back.replay.loaded()) << back.status;
  EXPECT_EQ(back.replay.layout, gui::ReplayLayout::side_by_side);
  EXPECT_EQ(back.replay.coloring, gui::ReplayColoring::error);
  EXPECT_EQ(back.replay.replay().unfiltered.poses.poses.size(), 788u);
  // Moved data: the session still restores, the panel says why it is empty.
  gui::Workbench moved;
  gui::apply_session(io::parse_session(text, "s"), "/nonexistent/s.session.json", moved);
  EXPECT_FALSE(moved.replay.loaded());
  EXPECT_NE(moved.status.find("replay not restored"), std::string::npos) << moved.status;
}

TEST(Session, AMovedSessionFolderFindsItsGaitAndReplayAndNamesWhatIsMissing) {
  // A session saved in a folder with its gait and run, the ground truth elsewhere; the folder is
  // then moved (to another depth, so no "../" path can still match by chance).
  HeadlessImGui imgui;
  const std::string data = std::string(GAITTRUST_SOURCE_DIR) + "/tests/data/";
  const auto root = std::filesystem::temp_directory_path() / "gaittrust_session_move";
  std::filesystem::remove_all(root);
  const auto from = root / "a", to = root / "b" / "c" / "moved";
  std::filesystem::create_directories(from);
  std::filesystem::copy_file(std::string(GAITTRUST_SOURCE_DIR) + "/assets/gaits/rolling.gait.json",
                             from / "g.gait.json");
  std::filesystem::copy_file(data + "freiburg1_xyz-rgbdslam.txt", from / "run.txt");
  std::filesystem::copy_file(data + "freiburg1_xyz-phase.csv", from / "phase.csv");
  gui::Workbench wb;
  wb.open_now((from / "g.gait.json").string());
  wb.replay.open = true;
  wb.replay.files.input = (from / "run.txt").string();
  wb.replay.files.phase_log = (from / "phase.csv").string();
  wb.replay.files.use_phase_log = true;
  wb.replay.files.groundtruth = data + "freiburg1_xyz-groundtruth.txt";
  gui::SessionAutosave((from / "s.session.json").string()).flush(wb);
  const io::Session saved = io::read_session_file((from / "s.session.json").string());
  EXPECT_EQ(saved.gait_path, "g.gait.json");
  EXPECT_EQ(saved.replay.input, "run.txt");
  EXPECT_EQ(
      saved.replay.groundtruth,
      std::filesystem::path(data + "freiburg1_xyz-groundtruth.txt").lexically_normal().string());

  std::filesystem::create_directories(to.parent_path());
  std::filesystem::rename(from, to);
  gui::Workbench back;
  gui::apply_session(io::read_session_file((to / "s.session.json").string()),
                     (to / "s.session.json").string(), back);
  EXPECT_EQ(back.message, "");
  EXPECT_EQ(back.doc.path(), (to / "g.gait.json").string());
  EXPECT_EQ(back.replay.files.input, (to / "run.txt").string());
  EXPECT_EQ(back.replay.files.phase_log, (to / "phase.csv").string());
  ASSERT_TRUE(back.replay.loaded()) << back.status;
  EXPECT_TRUE(back.replay.model().groundtruth().has_value());
  EXPECT_EQ(back.replay.replay().unfiltered.poses.poses.size(), 788u);

  // The session file alone, elsewhere: the gait keeps the session's copy, and the message names
  // the gait file and the run that are not there.
  const auto alone = root / "alone";
  std::filesystem::create_directories(alone);
  std::filesystem::copy_file(to / "s.session.json", alone / "s.session.json");
  gui::Workbench lost;
  gui::apply_session(io::read_session_file((alone / "s.session.json").string()),
                     (alone / "s.session.json").string(), lost);
  EXPECT_EQ(lost.doc.path(), "");
  EXPECT_EQ(io::format_gait(lost.doc.gait()), io::format_gait(back.doc.gait()));
  EXPECT_NE(lost.message.find((alone / "g.gait.json").string() + " not found"), std::string::npos)
      << lost.message;
  EXPECT_NE(lost.message.find("replay not restored"), std::string::npos) << lost.message;
  EXPECT_NE(lost.message.find((alone / "run.txt").string()), std::string::npos) << lost.message;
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

namespace {

std::filesystem::path scratch_dir(const char* name) {
  const auto dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace

TEST(Session, CorruptSessionIsSetAsideAndTheWorkbenchStartsClean) {
  const auto dir = scratch_dir("gaittrust_corrupt_session_test");
  const std::string path = (dir / "last.session.json").string();
  gui::Workbench edited;
  edited.doc.set_value("lateral.amplitude_rad", 0.77, 0.0);
  const std::string good = io::format_session(gui::session_of(edited));
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  };
  // Each corrupt session, and the key (or line) its message must name.
  const std::vector<std::pair<std::string, std::string>> cases{
      {"{\"format\": \"gaittrust.session/1\", \"gait\": ", "line 1"},
      {replaced("\"kind\": \"threshold\"", "\"kind\": \"sideways\""), "key rule.kind"},
      {replaced("\"kind\": \"threshold\"", "\"kind\": 7"), "key rule.kind"},
      {replaced("\"window\": 0.01", "\"window\": 0"), "key rule.window"},
      {replaced("\"ghosts\": true", "\"ghosts\": \"yes\""), "key view.ghosts"},
      {replaced("\"samples\": 1000", "\"samples\": 1000.5"), "key rule.samples"},
      {replaced("\"timeline\": 1.0", "\"timeline\": 5"), "key replay.timeline"},
      {replaced("\"coloring\": 0", "\"coloring\": 3"), "key replay.coloring"},
      {replaced("\"axes\": true", "\"axes\": true, \"colour\": 1"), "key replay.colour"},
      {replaced("\"amplitude_rad\": 0.77", "\"amplitude_rad\": \"big\""),
       "key gait.lateral.amplitude_rad"},
  };
  for (const auto& [text, where] : cases) {
    SCOPED_TRACE(where);
    io::write_file_atomically(path, text);
    std::filesystem::remove(path + ".bad");
    gui::Workbench wb;
    EXPECT_FALSE(gui::restore_session(path, wb));
    // Reported with the file and the key, set aside byte for byte, nothing applied.
    EXPECT_NE(wb.status.find(path), std::string::npos) << wb.status;
    EXPECT_NE(wb.status.find(where), std::string::npos) << wb.status;
    EXPECT_NE(wb.status.find(".bad"), std::string::npos) << wb.status;
    EXPECT_FALSE(std::filesystem::exists(path));
    EXPECT_EQ(slurp(path + ".bad"), text);
    EXPECT_EQ(wb.doc.gait(), gui::Workbench().doc.gait());
    EXPECT_EQ(wb.doc.rule(), gui::Workbench().doc.rule());
    // The clean workbench's session goes to the usual place; the corrupt one stays aside.
    gui::SessionAutosave autosave(path);
    autosave.flush(wb);
    EXPECT_EQ(slurp(path + ".bad"), text);
    EXPECT_EQ(io::read_session_file(path), gui::session_of(wb, dir.string()));
  }
  // The good session restores.
  io::write_file_atomically(path, good);
  gui::Workbench wb;
  EXPECT_TRUE(gui::restore_session(path, wb));
  EXPECT_DOUBLE_EQ(wb.doc.gait().lateral.amplitude_rad, 0.77);
  std::filesystem::remove_all(dir);
}

TEST(Session, AChangeReachesTheFileWithoutACleanExit) {
  // The view, the timing inputs and the replay panel's files change no document revision; each
  // still reaches the session file within a second, with no flush (the exit) ever called.
  const auto dir = scratch_dir("gaittrust_autosave_test");
  const std::string path = (dir / "last.session.json").string();
  HeadlessImGui imgui;
  gui::Workbench wb;
  gui::SessionAutosave autosave(path);
  double t = 0.0;
  auto frames_for = [&](double seconds) {
    for (const double end = t + seconds; t < end; t += 0.1) {
      imgui.frame(wb, t);
      autosave.after_frame(wb, t);
    }
  };
  frames_for(0.5);
  ASSERT_TRUE(std::filesystem::exists(path));
  wb.view.camera.yaw_deg = 12.5;
  frames_for(0.2);
  const auto written = [&] { return io::read_session_file(path); };
  EXPECT_NE(written().view.camera.yaw_deg, 12.5);  // at most one write a second
  frames_for(1.0);
  EXPECT_EQ(written().view.camera.yaw_deg, 12.5);
  wb.actions.push(gui::action::SetValue{"timing.dwell_factor", 4.5, t, ""});
  wb.replay.files.input = (dir / "run.tum").string();
  frames_for(1.2);
  EXPECT_EQ(written().timing.dwell_factor, 4.5);
  EXPECT_EQ(written().replay.input, "run.tum");  // relative to the session's folder
  wb.actions.push(gui::action::SetValue{"dorsal.amplitude_rad", 0.25, t, ""});
  frames_for(1.2);
  EXPECT_EQ(written().gait.dorsal.amplitude_rad, 0.25);
  EXPECT_TRUE(written().gait_unsaved);
  std::filesystem::remove_all(dir);
}

TEST(ScriptedRun, DragErrorsNameDragAndSetErrorsNameSet) {
  gui::Workbench wb;
  auto error_of = [&](const gui::ScriptOptions& opt) -> std::string {
    try {
      gui::ScriptedRun run(opt, wb);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  gui::ScriptOptions drag;
  for (const char* bad : {"no.such.key=0:1", "robot.joints=1:5", "rule.threshold_deg=10:400",
                          "lateral.amplitude_rad=0.4", "lateral.amplitude_rad=0.4:x"}) {
    drag.drag = bad;
    const std::string msg = error_of(drag);
    EXPECT_EQ(msg.rfind("--drag", 0), 0u) << bad << ": " << msg;
  }
  gui::ScriptOptions set;
  set.set = {"robot.joints=1"};
  EXPECT_EQ(error_of(set).rfind("--set", 0), 0u) << error_of(set);
  // A good drag starts at FROM and moves through the action path, one undo step.
  drag.drag = "lateral.amplitude_rad=0.4:0.8";
  gui::Workbench dragged;
  gui::ScriptedRun run(drag, dragged);
  EXPECT_DOUBLE_EQ(dragged.doc.gait().lateral.amplitude_rad, 0.4);
  HeadlessImGui imgui;
  for (int i = 0; i < 20; ++i) {
    run.before_frame(i / 60.0);
    imgui.frame(dragged, i / 60.0);
    run.after_frame({}, [](const std::string&) {});
  }
  const double f = 0.5 - 0.5 * std::cos(19 * 0.05);
  EXPECT_DOUBLE_EQ(dragged.doc.gait().lateral.amplitude_rad, 0.4 + 0.4 * f);
  ASSERT_TRUE(dragged.doc.undo());
  EXPECT_DOUBLE_EQ(dragged.doc.gait().lateral.amplitude_rad, 0.6);
  // An integer key moves in whole steps, as its slider does (a fraction would be rejected).
  drag.drag = "robot.joints=8:20";
  gui::Workbench joints;
  gui::ScriptedRun joint_run(drag, joints);
  for (int i = 0; i < 30; ++i) {
    joint_run.before_frame(i / 60.0);
    imgui.frame(joints, i / 60.0);
    joint_run.after_frame({}, [](const std::string&) {});
  }
  EXPECT_EQ(joints.status, "");
  EXPECT_EQ(joints.doc.gait().robot.joints,
            static_cast<int>(std::round(8 + 12 * (0.5 - 0.5 * std::cos(29 * 0.05)))));
}
