// Menus, shortcuts, file choosers, dropped files and the look, headless: every one goes through
// the workbench's action queue, so these drive the same path the window does.
#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <gaittrust/error.hpp>
#include <gaittrust/io/curve_csv.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/io/session_file.hpp>
#include <gaittrust/io/simulation_report_file.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <optional>
#include <thread>

#include "../support/shared_helpers.hpp"
#include "gui/dropped_file.hpp"
#include "gui/file_dialog.hpp"
#include "gui/session.hpp"
#include "gui/workbench.hpp"
#include "headless_imgui.hpp"

using namespace gaittrust;
using gaittrust::headless::HeadlessImGui;
using gui::DroppedKind;

extern char** environ;

using test_support::slurp;

using test_support::kGaitsDir;
using test_support::kTestData;

namespace {

void write(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

// Whether window a is drawn in front of window b (ImGui's display order, back to front).
bool front_of(const char* a, const char* b) {
  const ImGuiWindow* wa = ImGui::FindWindowByName(a);
  const ImGuiWindow* wb_ = ImGui::FindWindowByName(b);
  if (!wa || !wb_) {
    return false;
  }
  const ImVector<ImGuiWindow*>& order = ImGui::GetCurrentContext()->Windows;  // back to front
  int ia = -1, ib = -1;
  for (int i = 0; i < order.Size; ++i) {
    ia = order[i] == wa ? i : ia;
    ib = order[i] == wb_ ? i : ib;
  }
  return ia > ib;
}

// The replay panel opened by a dropped TUM run, over four frames.
bool open_replay_on_a_tum_run(HeadlessImGui& imgui, gui::Workbench& wb, double& t) {
  wb.actions.push(gui::action::DropFiles{{kTestData + "freiburg1_xyz-rgbdslam.txt"}});
  for (int i = 0; i < 4; ++i) imgui.frame(wb, t += 0.1);
  return wb.replay.open;
}

// Whether the panel was drawn in the last frame.
bool drawn(const char* title) {
  const ImGuiWindow* w = ImGui::FindWindowByName(title);
  return w && w->Active;
}

}  // namespace

TEST(DroppedFile, EachKindIsToldByItsContent) {
  const auto dir = test_support::fresh_temp_dir("gaittrust_drop_kinds");
  gui::Workbench wb;
  // Names that say nothing: the content decides.
  write(dir / "a", slurp(kGaitsDir + "slither.gait.json"));
  write(dir / "b", io::format_session(gui::session_of(wb)));
  write(dir / "c", io::format_trust(wb.table, io::TrustFileFormat::json));
  write(dir / "d", io::format_trust(wb.table, io::TrustFileFormat::csv));
  write(dir / "e", io::format_trust(wb.table, io::TrustFileFormat::yaml));
  write(dir / "f", io::format_trust(wb.table, io::TrustFileFormat::ros2));
  EXPECT_EQ(gui::classify_dropped_file((dir / "a").string()), DroppedKind::gait);
  EXPECT_EQ(gui::classify_dropped_file((dir / "b").string()), DroppedKind::session);
  for (const char* t : {"c", "d", "e", "f"}) {
    EXPECT_EQ(gui::classify_dropped_file((dir / t).string()), DroppedKind::trust_table) << t;
  }
  EXPECT_EQ(gui::classify_dropped_file(kTestData + "freiburg1_xyz-phase.csv"),
            DroppedKind::phase_log);
  for (const char* f :
       {"freiburg1_xyz-rgbdslam.txt", "KITTI_00_gt.txt", "intel.g2o", "smallGrid3D.g2o"}) {
    EXPECT_EQ(gui::classify_dropped_file(kTestData + f), DroppedKind::replay_input) << f;
  }
  std::filesystem::create_directories(dir / "sim");
  write(dir / "sim" / "report.json", io::format_simulation_report(SimulationReport{}));
  EXPECT_EQ(gui::classify_dropped_file((dir / "sim").string()), DroppedKind::replay_folder);
}

TEST(DroppedFile, AnythingElseIsAnErrorNamingTheFileAndLine) {
  const auto dir = test_support::fresh_temp_dir("gaittrust_drop_bad");
  write(dir / "picture.png", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16));
  write(dir / "notes.txt", "1 2 3 4 5 6 7 8\nhello world\n");  // line 1 reads as TUM
  write(dir / "words.txt", "hello world\n");
  auto message = [](const std::filesystem::path& p) -> std::string {
    try {
      gui::classify_dropped_file(p.string());
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message(dir / "picture.png").find("picture.png"), std::string::npos);
  const std::string notes = message(dir / "notes.txt");
  EXPECT_NE(notes.find("notes.txt"), std::string::npos) << notes;
  EXPECT_NE(notes.find("line 2"), std::string::npos) << notes;
  EXPECT_NE(message(dir / "words.txt").find("words.txt: line 1"), std::string::npos);
  EXPECT_NE(message(dir).find("simulation folder"), std::string::npos);  // no report.json
  EXPECT_NE(message(dir / "missing").find("missing"), std::string::npos);
}

TEST(DropFiles, OpenEachKindWhereItsMenuItemWould) {
  HeadlessImGui imgui;
  gui::Workbench wb;
  const auto dir = test_support::fresh_temp_dir("gaittrust_drop_open");
  const std::string trust = (dir / "t.trust.csv").string();
  io::write_trust_file(trust, wb.table, io::TrustFileFormat::csv);
  wb.actions.push(gui::action::DropFiles{
      {kGaitsDir + "rolling.gait.json", trust, kTestData + "freiburg1_xyz-rgbdslam.txt",
       kTestData + "freiburg1_xyz-groundtruth.txt", kTestData + "freiburg1_xyz-phase.csv"}});
  for (int i = 0; i < 4; ++i) imgui.frame(wb, i);
  EXPECT_EQ(wb.message, "");
  EXPECT_EQ(wb.doc.path(), kGaitsDir + "rolling.gait.json");
  EXPECT_EQ(wb.overlay_path, trust);
  ASSERT_TRUE(wb.overlay.has_value());
  EXPECT_TRUE(wb.replay.open);
  ASSERT_TRUE(wb.replay.loaded());
  EXPECT_EQ(wb.replay.files.input, kTestData + "freiburg1_xyz-rgbdslam.txt");
  EXPECT_EQ(wb.replay.files.groundtruth, kTestData + "freiburg1_xyz-groundtruth.txt");
  EXPECT_TRUE(wb.replay.files.use_phase_log);
  EXPECT_TRUE(wb.replay.model().groundtruth().has_value());

  // A gait dropped over unsaved changes asks first, as File > Open does.
  wb.actions.push(gui::action::SetValue{"lateral.amplitude_rad", 0.3, 100.0, ""});
  wb.actions.push(gui::action::DropFiles{{kGaitsDir + "slither.gait.json"}});
  for (int i = 0; i < 3; ++i) imgui.frame(wb, 101 + i);
  EXPECT_TRUE(wb.asking_about_unsaved_changes());
  EXPECT_EQ(wb.doc.path(), kGaitsDir + "rolling.gait.json");
  wb.actions.push(gui::action::AnswerUnsaved{gui::action::AnswerUnsaved::Choice::discard});
  imgui.frame(wb, 110);
  EXPECT_EQ(wb.doc.path(), kGaitsDir + "slither.gait.json");

  // A file that is none of them: the status bar and the message name it; the rest still opens.
  write(dir / "junk.txt", "hello\n");
  wb.actions.push(gui::action::DropFiles{{(dir / "junk.txt").string(), kTestData + "intel.g2o"}});
  for (int i = 0; i < 3; ++i) imgui.frame(wb, 120 + i);
  EXPECT_NE(wb.message.find("junk.txt: line 1"), std::string::npos) << wb.message;
  EXPECT_NE(wb.status.find("intel.g2o"), std::string::npos) << wb.status;
  EXPECT_EQ(wb.replay.files.input, kTestData + "intel.g2o");
  EXPECT_FALSE(wb.replay.files.use_phase_log);  // the old run's phase log is not the graph's
  wb.actions.push(gui::action::DismissMessage{});
  imgui.frame(wb, 130);
  EXPECT_EQ(wb.message, "");
}

TEST(DropFiles, KittiTimesBecomeTheReplayStampsInOneDropOrAfterThePoses) {
  HeadlessImGui imgui;
  const auto dir = test_support::fresh_temp_dir("gaittrust_drop_kitti_times");
  // KITTI's times.txt for the 4541 poses: one time per row, increasing (the last row without a
  // newline, as files cut by hand end).
  std::string times;
  for (int k = 0; k < 4541; ++k) times += std::to_string(0.1 * k) + (k < 4540 ? "\n" : "");
  write(dir / "times.txt", times);
  const std::string stamps = (dir / "times.txt").string(), poses = kTestData + "KITTI_00_ORB.txt";
  EXPECT_EQ(gui::classify_dropped_file(stamps), DroppedKind::replay_stamps);
  write(dir / "down.txt", "0.0\n0.2\n0.1\n");  // not increasing: not times
  EXPECT_THROW(gui::classify_dropped_file((dir / "down.txt").string()), InputError);

  gui::Workbench both;  // one drop
  both.actions.push(gui::action::DropFiles{{stamps, poses}});
  for (int i = 0; i < 4; ++i) imgui.frame(both, i);
  EXPECT_EQ(both.message, "");
  EXPECT_EQ(both.replay.files.input, poses);
  EXPECT_EQ(both.replay.files.stamps, stamps);
  ASSERT_TRUE(both.replay.loaded()) << both.status;
  EXPECT_EQ(both.replay.replay().unfiltered.poses.poses.size(), 4541u);
  EXPECT_DOUBLE_EQ(both.replay.replay().unfiltered.poses.poses.back().timestamp_s, 454.0);
  // Then the same poses with too few times: the error names the file and line, and the panel's
  // fields (and the session) still name the files of what is shown, the last good load.
  std::string short_times;
  for (int k = 0; k < 100; ++k) short_times += std::to_string(0.1 * k) + "\n";
  write(dir / "short_times.txt", short_times);
  both.actions.push(gui::action::DropFiles{{poses, (dir / "short_times.txt").string()}});
  for (int i = 0; i < 4; ++i) imgui.frame(both, 5 + i);
  EXPECT_NE(both.message.find("short_times.txt"), std::string::npos) << both.message;
  ASSERT_TRUE(both.replay.loaded());
  EXPECT_EQ(both.replay.files.stamps, stamps);
  EXPECT_EQ(both.replay.files.input, poses);
  EXPECT_EQ(both.replay.replay().unfiltered.poses.poses.size(), 4541u);
  both.actions.push(gui::action::DismissMessage{});
  imgui.frame(both, 9);

  gui::Workbench after;  // the poses first (they need times: an error), then the times
  after.actions.push(gui::action::DropFiles{{poses}});
  for (int i = 0; i < 4; ++i) imgui.frame(after, i);
  EXPECT_FALSE(after.replay.loaded());
  after.actions.push(gui::action::DismissMessage{});
  after.actions.push(gui::action::DropFiles{{stamps}});
  for (int i = 0; i < 4; ++i) imgui.frame(after, 10 + i);
  EXPECT_EQ(after.message, "");
  EXPECT_EQ(after.replay.files.input, poses);
  EXPECT_EQ(after.replay.files.stamps, stamps);
  ASSERT_TRUE(after.replay.loaded()) << after.status;
  EXPECT_EQ(after.replay.replay().unfiltered.poses.poses.size(), 4541u);
}

TEST(Menus, ExportsWriteWhatTheCommandLineWrites) {
  HeadlessImGui imgui;
  gui::Workbench wb;
  const auto dir = test_support::fresh_temp_dir("gaittrust_menu_exports");
  wb.actions.push(gui::action::ExportFigure{(dir / "f.png").string()});
  wb.actions.push(gui::action::ExportCurveCsv{(dir / "c.csv").string()});
  wb.actions.push(gui::action::ExportFigure{(dir / "missing" / "f.png").string()});
  imgui.frame(wb, 0.0);
  const std::string png = slurp(dir / "f.png");
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_EQ(slurp(dir / "c.csv"), io::format_curve_csv(wb.curve));
  EXPECT_NE(wb.message.find("missing"), std::string::npos) << wb.message;
}

TEST(Menus, NewFromPresetAsksAboutUnsavedChangesAndHasNoFile) {
  HeadlessImGui imgui;
  gui::Workbench wb;
  wb.open_now(kGaitsDir + "sidewind.gait.json");
  wb.actions.push(gui::action::SetValue{"lateral.amplitude_rad", 0.3, 0.0, ""});
  wb.actions.push(gui::action::NewFromPreset{"rolling"});
  imgui.frame(wb, 0.0);
  EXPECT_EQ(wb.pending(), gui::Workbench::Pending::new_document);
  wb.actions.push(gui::action::AnswerUnsaved{gui::action::AnswerUnsaved::Choice::discard});
  imgui.frame(wb, 1.0);
  EXPECT_EQ(wb.doc.gait(), *find_preset("rolling"));
  EXPECT_TRUE(wb.doc.path().empty());
  EXPECT_FALSE(wb.doc.dirty());
  EXPECT_FALSE(wb.doc.can_undo());
  EXPECT_EQ(wb.doc.recent_files().front(), kGaitsDir + "sidewind.gait.json");
  wb.actions.push(gui::action::NewFromPreset{"no such preset"});
  imgui.frame(wb, 2.0);
  EXPECT_NE(wb.message.find("no such preset"), std::string::npos);
}

TEST(Menus, ViewSettingsRoundTripThroughTheSession) {
  HeadlessImGui imgui;
  gui::Workbench wb;
  wb.actions.push(gui::action::SetTheme{gui::Theme::light});
  wb.actions.push(gui::action::SetUiScale{1.5});
  wb.actions.push(gui::action::ShowPanel{gui::Panel::trust, false});
  wb.actions.push(gui::action::SetUiScale{9.0});  // refused, with a message
  imgui.frame(wb, 0.0);
  EXPECT_EQ(wb.ui.ui_scale, 1.5);
  EXPECT_NE(wb.message.find("UI scale"), std::string::npos);
  wb.ui.last_folder = "/tmp";
  const io::Session s = io::parse_session(io::format_session(gui::session_of(wb)), "s");
  gui::Workbench restored;
  gui::apply_session(s, "s.session.json", restored);
  EXPECT_EQ(restored.ui, wb.ui);
  EXPECT_EQ(restored.ui.theme, gui::Theme::light);
  EXPECT_FALSE(restored.ui.panels.trust);
  // Out-of-range values in the file are errors naming the key.
  std::string text = io::format_session(s);
  text.replace(text.find("\"ui_scale\": 1.5"), 15, "\"ui_scale\": 7");
  try {
    io::parse_session(text, "s");
    ADD_FAILURE() << "ui_scale 7 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("key ui.ui_scale"), std::string::npos) << e.what();
  }
  wb.actions.push(gui::action::ResetLayout{});
  imgui.frame(wb, 1.0);
  EXPECT_TRUE(wb.ui.panels.trust);
}

TEST(Shortcuts, KeysQueueTheMenusActions) {
  HeadlessImGui imgui;
  ImGuiIO& io = ImGui::GetIO();
  io.KeyMap[ImGuiKey_Space] = 32;  // as the GLFW backend maps them
  io.KeyMap[ImGuiKey_RightArrow] = 262;
  io.KeyMap[ImGuiKey_End] = 269;
  const auto dir = test_support::fresh_temp_dir("gaittrust_shortcuts");
  const std::string path = (dir / "g.gait.json").string();
  io::write_gait_file(path, *find_preset("slither"));
  gui::Workbench wb;
  wb.open_now(path);
  imgui.frame(wb, 0.0);
  double t = 1.0;
  auto press = [&](int key, bool ctrl = false) {
    io.KeyCtrl = ctrl;
    io.KeysDown[key] = true;
    imgui.frame(wb, t += 0.1);
    io.KeysDown[key] = false;
    io.KeyCtrl = false;
    imgui.frame(wb, t += 0.1);
  };
  press(32);
  EXPECT_TRUE(wb.view.playing);
  press(32);
  EXPECT_FALSE(wb.view.playing);
  const double phase = wb.view.phase;
  press(262);
  EXPECT_NEAR(wb.view.phase, phase + 0.01, 1e-12);
  press(269);
  EXPECT_NEAR(wb.view.phase, 1.0 - 1.0 / wb.curve.samples, 1e-12);
  press(290);  // F1
  EXPECT_TRUE(wb.show_shortcuts);
  // Ctrl+S saves to the gait's file; Ctrl+E exports to the Trust panel's path.
  wb.actions.push(gui::action::SetValue{"lateral.amplitude_rad", 0.25, t, ""});
  imgui.frame(wb, t += 0.1);
  ASSERT_TRUE(wb.doc.dirty());
  press('S', true);
  EXPECT_FALSE(wb.doc.dirty());
  EXPECT_EQ(io::read_gait_file(path).lateral.amplitude_rad, 0.25);
  wb.fields.export_path = (dir / "t.yaml").string();
  wb.fields.export_format = io::TrustFileFormat::yaml;
  press('E', true);
  EXPECT_EQ(slurp(dir / "t.yaml"), io::format_trust(wb.table, io::TrustFileFormat::yaml));
  // Ctrl+O asks for a file (the typed path here); no shortcut fires while it asks.
  wb.dialog.chooser = gui::Chooser::typed;
  press('O', true);
  EXPECT_TRUE(wb.dialog.asking());
  press(32);
  EXPECT_FALSE(wb.view.playing);
  press('Q', true);
  EXPECT_FALSE(wb.quit_confirmed());
}

namespace {

// A stand-in for zenity on PATH: prints `answer` and exits with `code`, as the real one does.
std::string fake_chooser(const std::filesystem::path& dir, const std::string& answer, int code) {
  const auto bin = dir / "bin";
  std::filesystem::create_directories(bin);
  write(bin / "zenity", "#!/bin/sh\necho \"$@\" > " + (dir / "args").string() + "\nprintf '" +
                            answer + "\\n'\nexit " + std::to_string(code) + "\n");
  ::chmod((bin / "zenity").c_str(), 0755);
  return bin.string();
}

// Frames of the dialog alone until it says why the typed path took over.
void frames_until_fallback(gui::FileDialog& d) {
  for (int i = 0; i < 800 && d.fallback_reason().empty(); ++i) {
    ImGui::NewFrame();
    d.frame();
    ImGui::Render();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

struct PathGuard {
  std::string old = std::getenv("PATH") ? std::getenv("PATH") : "";
  ~PathGuard() { ::setenv("PATH", old.c_str(), 1); }
};

}  // namespace

// A chooser wrapper that leaves a child holding its standard output: the workbench neither waits
// for that child when the question is withdrawn (or the workbench quits), nor misses the answer
// when the wrapper has given it and ended.
TEST(FileDialog, AChoosersChildrenHoldingItsOutputNeverKeepTheWorkbenchWaiting) {
  HeadlessImGui imgui;
  PathGuard guard;
  ::unsetenv("GAITTRUST_FILE_CHOOSER");
  ::unsetenv("DBUS_SESSION_BUS_ADDRESS");
  ::setenv("XDG_RUNTIME_DIR", test_support::fresh_temp_dir("gaittrust_no_runtime_bus2").c_str(), 1);
  const auto dir = test_support::fresh_temp_dir("gaittrust_fake_zenity_children");
  const auto bin = dir / "bin";
  std::filesystem::create_directories(bin);
  ::setenv("PATH", (bin.string() + ":" + guard.old).c_str(), 1);
  using Clock = std::chrono::steady_clock;
  auto seconds_since = [](Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  };

  // Withdrawn while the wrapper waits on a child that holds the pipe (it ignores nothing: the
  // old code signalled only the wrapper and then waited for the pipe to close, for 300 s).
  write(bin / "zenity", "#!/bin/sh\nsleep 300\necho /nowhere\n");
  ::chmod((bin / "zenity").c_str(), 0755);
  auto d = std::make_unique<gui::FileDialog>();
  d->ask(gui::FilePurpose::open, "/tmp/");
  for (int i = 0; i < 20; ++i) {
    ImGui::NewFrame();
    d->frame();
    ImGui::Render();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(d->asking());
  const auto t0 = Clock::now();
  d->ask(gui::FilePurpose::open, "/tmp/");  // a new question withdraws the open one
  EXPECT_LT(seconds_since(t0), 5.0);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const auto t1 = Clock::now();
  d.reset();  // ... and so does the end of the workbench
  EXPECT_LT(seconds_since(t1), 5.0);

  // The wrapper answers and ends, its child still holding the pipe: the answer arrives.
  const std::string out = (dir / "chosen.png").string();
  write(bin / "zenity", "#!/bin/sh\nsleep 300 &\necho '" + out + "'\nexit 0\n");
  ::chmod((bin / "zenity").c_str(), 0755);
  gui::Workbench wb;
  const auto t2 = Clock::now();
  wb.actions.push(gui::action::ChooseFile{gui::FilePurpose::export_figure});
  for (int i = 0; i < 500 && !std::filesystem::exists(out); ++i) {
    imgui.frame(wb, i * 0.01);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(std::filesystem::exists(out)) << wb.status;
  EXPECT_LT(seconds_since(t2), 5.0);
}

TEST(FileDialog, TheDesktopChooserRunsBesideTheFrameLoop) {
  HeadlessImGui imgui;
  PathGuard guard;
  ::unsetenv("GAITTRUST_FILE_CHOOSER");
  ::unsetenv("DBUS_SESSION_BUS_ADDRESS");  // no session bus: no portal
  ::setenv("XDG_RUNTIME_DIR", test_support::fresh_temp_dir("gaittrust_no_runtime_bus").c_str(), 1);
  const auto dir = test_support::fresh_temp_dir("gaittrust_fake_zenity");
  const std::string out = (dir / "chosen.png").string();
  ::setenv("PATH", (fake_chooser(dir, out, 0) + ":" + guard.old).c_str(), 1);
  EXPECT_EQ(gui::detect_chooser(), gui::Chooser::zenity);
  gui::Workbench wb;
  wb.actions.push(gui::action::ChooseFile{gui::FilePurpose::export_figure});
  // Frames keep running while the chooser is open; its answer becomes the export.
  for (int i = 0; i < 400 && !std::filesystem::exists(out); ++i) {
    imgui.frame(wb, i * 0.01);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_TRUE(std::filesystem::exists(out)) << wb.status;
  EXPECT_NE(slurp(dir / "args").find("--save"), std::string::npos);
  EXPECT_EQ(wb.ui.last_folder, dir.string());

  // Cancelled (exit 1): nothing. Failed (exit 5): the typed path takes over, saying why.
  ::setenv("PATH", (fake_chooser(dir, "", 1) + ":" + guard.old).c_str(), 1);
  gui::FileDialog cancelled;
  cancelled.ask(gui::FilePurpose::open, "/tmp/");
  for (int i = 0; i < 400 && cancelled.asking(); ++i) {
    imgui.frame(wb, 10 + i * 0.01);
    cancelled.frame();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_FALSE(cancelled.asking());
  ::setenv("PATH", (fake_chooser(dir, "", 5) + ":" + guard.old).c_str(), 1);
  gui::FileDialog failed;
  failed.ask(gui::FilePurpose::open, "/tmp/");
  frames_until_fallback(failed);
  EXPECT_TRUE(failed.asking());
  EXPECT_NE(failed.fallback_reason().find("exit 5"), std::string::npos);
}

TEST(FileDialog, ChooserCommandsAskForTheRightKind) {
  using gui::Chooser, gui::FilePurpose;
  const auto z = gui::chooser_command(Chooser::zenity, FilePurpose::open_replay_folder, "/d/");
  EXPECT_NE(std::find(z.begin(), z.end(), "--directory"), z.end());
  const auto k = gui::chooser_command(Chooser::kdialog, FilePurpose::save_as, "/d/g.gait.json");
  EXPECT_EQ(k[3], "--getsavefilename");
  EXPECT_EQ(k[4], "/d/g.gait.json");
  EXPECT_TRUE(gui::chooser_command(Chooser::typed, FilePurpose::open, "").empty());
}

namespace {

// A private session bus (dbus-daemon with a configuration of its own: no service files, so no
// real portal is ever started) and, on it, fake_portal answering the FileChooser's questions.
// The test process's DBUS_SESSION_BUS_ADDRESS points at it while it lives.
class PrivateBus {
 public:
  explicit PrivateBus(const std::filesystem::path& dir) : dir_(dir) {
    const auto cfg = dir / "bus.conf";
    write(cfg,
          "<!DOCTYPE busconfig PUBLIC \"-//freedesktop//DTD D-Bus Bus Configuration 1.0//EN\" "
          "\"http://www.freedesktop.org/standards/dbus/1.0/busconfig.dtd\">\n<busconfig>"
          "<type>session</type><listen>unix:dir=" +
              dir.string() +
              "</listen><auth>EXTERNAL</auth><policy context=\"default\">"
              "<allow send_destination=\"*\" eavesdrop=\"true\"/><allow eavesdrop=\"true\"/>"
              "<allow own=\"*\"/></policy></busconfig>\n");
    address_ = spawn_reading_line(
        {"dbus-daemon", "--config-file=" + cfg.string(), "--nofork", "--print-address=1"},
        bus_pid_);
    if (const char* old = std::getenv("DBUS_SESSION_BUS_ADDRESS")) old_ = old;
    ::setenv("DBUS_SESSION_BUS_ADDRESS", address_.c_str(), 1);
  }
  ~PrivateBus() {
    for (pid_t pid : {portal_pid_, bus_pid_}) {
      if (pid > 0) {
        ::kill(pid, SIGTERM);
        ::waitpid(pid, nullptr, 0);
      }
    }
    if (old_) {
      ::setenv("DBUS_SESSION_BUS_ADDRESS", old_->c_str(), 1);
    } else {
      ::unsetenv("DBUS_SESSION_BUS_ADDRESS");
    }
  }
  const std::string& address() const { return address_; }
  // fake_portal answering every question with `answer` ("uri URI", "cancel" or "error").
  void start_portal(const std::vector<std::string>& answer) {
    std::vector<std::string> argv{FAKE_PORTAL, record().string()};
    argv.insert(argv.end(), answer.begin(), answer.end());
    EXPECT_EQ(spawn_reading_line(argv, portal_pid_), "ready");
  }
  std::filesystem::path record() const { return dir_ / "portal_calls"; }
  void stop_portal() {
    ::kill(portal_pid_, SIGTERM);
    ::waitpid(portal_pid_, nullptr, 0);
    portal_pid_ = -1;
  }

 private:
  // Starts argv with its stdout on a pipe and returns its first line.
  static std::string spawn_reading_line(const std::vector<std::string>& argv, pid_t& pid) {
    int fds[2];
    if (::pipe(fds) != 0) return "";
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const int rc = ::posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[1]);
    std::string line;
    char c;
    while (rc == 0 && ::read(fds[0], &c, 1) == 1 && c != '\n') line += c;
    ::close(fds[0]);
    if (rc != 0) pid = -1;
    return line;
  }

  std::filesystem::path dir_;
  std::string address_;
  std::optional<std::string> old_;
  pid_t bus_pid_ = -1, portal_pid_ = -1;
};

// Runs frames until `until` holds (at most 4 s of frames; the bus answers in milliseconds).
template <class Until>
void frames_until(HeadlessImGui& imgui, gui::Workbench& wb, Until until) {
  for (int i = 0; i < 800 && !until(); ++i) {
    imgui.frame(wb, 100 + i * 0.01);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

std::string file_uri(const std::string& path) {
  std::string uri = "file://";
  for (char c : path) uri += c == ' ' ? std::string("%20") : c == '%' ? "%25" : std::string(1, c);
  return uri;
}

}  // namespace

TEST(FileDialog, FileUrisBecomeLocalPathsPercentDecoded) {
  EXPECT_EQ(gui::path_of_file_uri("file:///a%20b/c%25d.gait.json"), "/a b/c%d.gait.json");
  EXPECT_EQ(gui::path_of_file_uri("file://localhost/x/%C3%A9.txt"), "/x/\xC3\xA9.txt");
  EXPECT_EQ(gui::path_of_file_uri("file:///plain"), "/plain");
  EXPECT_EQ(gui::path_of_file_uri("https://example.org/x"), "");
  EXPECT_EQ(gui::path_of_file_uri("file://otherhost/x"), "");
  EXPECT_EQ(gui::path_of_file_uri("file:///bad%2"), "");
  EXPECT_EQ(gui::path_of_file_uri("file:///bad%zz"), "");
  EXPECT_EQ(gui::path_of_file_uri("file:///nul%00"), "");
}

TEST(FileDialog, ThePortalChoosesFirstStartingInTheRememberedFolder) {
  HeadlessImGui imgui;
  PathGuard guard;
  ::unsetenv("GAITTRUST_FILE_CHOOSER");
  const auto dir = test_support::fresh_temp_dir("gaittrust_portal_open");
  // zenity on PATH too: the portal comes first, zenity is never started.
  ::setenv("PATH", (fake_chooser(dir, "/nowhere", 0) + ":" + guard.old).c_str(), 1);
  std::filesystem::create_directories(dir / "with space" / "start");
  const std::string gait = (dir / "with space" / "my 100% gait.gait.json").string();
  write(gait, slurp(kGaitsDir + "rolling.gait.json"));
  PrivateBus bus(dir);
  ASSERT_FALSE(bus.address().empty());
  bus.start_portal({"uri", file_uri(gait)});
  EXPECT_EQ(gui::detect_chooser(), gui::Chooser::portal);
  gui::Workbench wb;
  wb.ui.last_folder = (dir / "with space" / "start").string();
  wb.actions.push(gui::action::ChooseFile{gui::FilePurpose::open});
  frames_until(imgui, wb, [&] { return wb.doc.path() == gait; });
  EXPECT_EQ(wb.doc.path(), gait) << wb.status;
  EXPECT_FALSE(wb.dialog.asking());
  EXPECT_EQ(wb.dialog.chooser, gui::Chooser::portal);
  const std::string calls = slurp(bus.record());
  EXPECT_EQ(calls.rfind("OpenFile title=Open a gait file or a session handle_token=gaittrust", 0),
            0u)
      << calls;
  EXPECT_NE(
      calls.find(" current_folder=" + (dir / "with space" / "start").string() + " current_name= "),
      std::string::npos)
      << calls;
  EXPECT_NE(calls.find("directory=0"), std::string::npos) << calls;
  EXPECT_FALSE(std::filesystem::exists(dir / "args"));  // zenity's record
}

TEST(FileDialog, ThePortalSavesWithTheProposedNameInTheRememberedFolder) {
  HeadlessImGui imgui;
  PathGuard guard;
  ::unsetenv("GAITTRUST_FILE_CHOOSER");
  const auto dir = test_support::fresh_temp_dir("gaittrust_portal_save");
  const std::string out = (dir / "chosen figure.png").string();
  PrivateBus bus(dir);
  bus.start_portal({"uri", file_uri(out)});
  gui::Workbench wb;
  wb.ui.last_folder = dir.string();
  wb.actions.push(gui::action::ChooseFile{gui::FilePurpose::export_figure});
  frames_until(imgui, wb, [&] { return std::filesystem::exists(out); });
  ASSERT_TRUE(std::filesystem::exists(out)) << wb.status;
  const std::string calls = slurp(bus.record());
  EXPECT_NE(calls.find("SaveFile "), std::string::npos) << calls;
  EXPECT_NE(calls.find(" current_folder=" + dir.string() + " current_name=" + wb.doc.gait().name +
                       ".png "),
            std::string::npos)
      << calls;
}

TEST(FileDialog, CancelledInThePortalNothingOpensAndNoOtherChooserAsks) {
  HeadlessImGui imgui;
  PathGuard guard;
  ::unsetenv("GAITTRUST_FILE_CHOOSER");
  const auto dir = test_support::fresh_temp_dir("gaittrust_portal_cancel");
  ::setenv("PATH",
           (fake_chooser(dir, kGaitsDir + "rolling.gait.json", 0) + ":" + guard.old).c_str(), 1);
  PrivateBus bus(dir);
  bus.start_portal({"cancel"});
  gui::Workbench wb;
  wb.actions.push(gui::action::ChooseFile{gui::FilePurpose::open});
  imgui.frame(wb, 0.0);
  EXPECT_TRUE(wb.dialog.asking());
  frames_until(imgui, wb, [&] { return !wb.dialog.asking(); });
  EXPECT_FALSE(wb.dialog.asking());
  for (int i = 0; i < 5; ++i) imgui.frame(wb, 50 + i);
  EXPECT_EQ(wb.doc.path(), "");
  EXPECT_NE(slurp(bus.record()).find("OpenFile "), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "args"));  // zenity was not asked instead
  EXPECT_EQ(wb.dialog.chooser, gui::Chooser::portal);
}

TEST(FileDialog, AQuestionThePortalNeverAnswersIsWithdrawnOrHandedOnWithoutWaiting) {
  // The user has not answered yet: frames keep running, nothing else asks; a new question (or
  // the workbench closing) withdraws it at once (Request.Close), never waiting for the user; a
  // portal that leaves the bus hands the question on.
  HeadlessImGui imgui;
  PathGuard guard;
  ::unsetenv("GAITTRUST_FILE_CHOOSER");
  const auto dir = test_support::fresh_temp_dir("gaittrust_portal_silent");
  PrivateBus bus(dir);
  bus.start_portal({"silent"});
  gui::Workbench wb;
  wb.actions.push(gui::action::ChooseFile{gui::FilePurpose::open});
  frames_until(imgui, wb, [&] { return std::filesystem::exists(bus.record()); });
  for (int i = 0; i < 20; ++i) imgui.frame(wb, 50 + i);
  EXPECT_TRUE(wb.dialog.asking());
  EXPECT_EQ(wb.dialog.fallback_reason(), "");
  wb.dialog.ask(gui::FilePurpose::save_as, (dir / "g.gait.json").string());
  frames_until(imgui, wb,
               [&] { return slurp(bus.record()).find("SaveFile") != std::string::npos; });
  EXPECT_TRUE(wb.dialog.asking());
  EXPECT_EQ(wb.dialog.purpose(), gui::FilePurpose::save_as);
  // The portal leaves the bus before answering: the next chooser (the typed path here) asks.
  ::setenv("PATH", (dir / "empty").c_str(), 1);
  bus.stop_portal();
  frames_until(imgui, wb, [&] { return !wb.dialog.fallback_reason().empty(); });
  EXPECT_TRUE(wb.dialog.asking());
  EXPECT_EQ(wb.dialog.fallback_reason(), "the portal left the bus");
}

TEST(FileDialog, APortalThatLeavesWithTheCallUnansweredHandsTheQuestionOn) {
  // Leaving while the call is on its way (the call fails with NoReply) is the same event as
  // leaving after it: the same reason, and the next chooser asks. Before, the reason was "the
  // portal's file chooser failed: ... NoReply", and the test above failed whenever the portal
  // stopped before its reply was sent.
  HeadlessImGui imgui;
  PathGuard guard;
  ::unsetenv("GAITTRUST_FILE_CHOOSER");
  const auto dir = test_support::fresh_temp_dir("gaittrust_portal_vanish");
  PrivateBus bus(dir);
  bus.start_portal({"vanish"});
  ::setenv("PATH", (dir / "empty").c_str(), 1);
  gui::Workbench wb;
  wb.actions.push(gui::action::ChooseFile{gui::FilePurpose::open});
  frames_until(imgui, wb, [&] { return !wb.dialog.fallback_reason().empty(); });
  EXPECT_TRUE(wb.dialog.asking());
  EXPECT_EQ(wb.dialog.fallback_reason(), "the portal left the bus");
}

TEST(FileDialog, WithoutAPortalOnTheBusZenityAsksThenTheTypedPath) {
  HeadlessImGui imgui;
  PathGuard guard;
  ::unsetenv("GAITTRUST_FILE_CHOOSER");
  const auto dir = test_support::fresh_temp_dir("gaittrust_portal_none");
  const std::string gait = kGaitsDir + "rolling.gait.json";
  ::setenv("PATH", (fake_chooser(dir, gait, 0) + ":" + guard.old).c_str(), 1);
  {
    PrivateBus bus(dir);  // a bus, nobody on it
    gui::Workbench wb;
    wb.actions.push(gui::action::ChooseFile{gui::FilePurpose::open});
    frames_until(imgui, wb, [&] { return wb.doc.path() == gait; });
    EXPECT_EQ(wb.doc.path(), gait) << wb.status;
    EXPECT_TRUE(std::filesystem::exists(dir / "args"));  // zenity's record
    EXPECT_EQ(wb.dialog.chooser, gui::Chooser::zenity);  // the portal is not asked again
    EXPECT_FALSE(std::filesystem::exists(bus.record()));
  }
  // A bus address that leads nowhere and no zenity: the typed path asks at once, saying why.
  ::setenv("PATH", (dir / "empty").c_str(), 1);
  ::setenv("DBUS_SESSION_BUS_ADDRESS", ("unix:path=" + (dir / "no_bus").string()).c_str(), 1);
  gui::FileDialog typed;
  EXPECT_EQ(gui::detect_chooser(), gui::Chooser::portal);
  typed.ask(gui::FilePurpose::open, "/tmp/");
  frames_until_fallback(typed);
  EXPECT_TRUE(typed.asking());
  EXPECT_NE(typed.fallback_reason().find("no session bus"), std::string::npos)
      << typed.fallback_reason();
  EXPECT_EQ(typed.chooser, gui::Chooser::typed);
  ::unsetenv("DBUS_SESSION_BUS_ADDRESS");
}

TEST(Sliders, ADragIsOneUndoStepHoweverSlowItsFrames) {
  // Frames a second apart (a loaded machine): each edit of the drag is more than
  // Document::kMergeSeconds after the previous one, yet the drag is one step, as the user made it.
  // Before the fix, the edits were stamped with their frame's time and undo went back one frame.
  HeadlessImGui imgui;
  ImGuiIO& io = ImGui::GetIO();
  gui::Workbench wb;
  imgui.frame(wb, 0.0);
  imgui.frame(wb, 0.1);
  const auto& r = wb.drawn.items.at("lateral.amplitude_rad");
  const float y = 0.5f * (r[1] + r[3]);
  const double a0 = wb.doc.gait().lateral.amplitude_rad;
  double t = 1.0;
  for (const float dx : {10.0f, 40.0f, 70.0f, 100.0f}) {
    io.MousePos = ImVec2(r[0] + dx, y);
    io.MouseDown[0] = true;
    imgui.frame(wb, t += 1.0);
  }
  io.MouseDown[0] = false;
  imgui.frame(wb, t += 1.0);
  imgui.frame(wb, t += 1.0);
  ASSERT_NE(wb.doc.gait().lateral.amplitude_rad, a0);
  wb.actions.push(gui::action::Undo{});
  imgui.frame(wb, t += 1.0);
  EXPECT_EQ(wb.doc.gait().lateral.amplitude_rad, a0);
  EXPECT_FALSE(wb.doc.can_undo());
}

namespace {
// Presses Enter in the typed-path chooser until it answers (or 10 tries).
void press_enter_in_chooser(HeadlessImGui& imgui, gui::Workbench& wb, double& t) {
  ImGuiIO& io = ImGui::GetIO();
  io.KeyMap[ImGuiKey_Enter] = 257;
  for (int i = 0; i < 10 && wb.dialog.asking(); ++i) {
    io.KeysDown[257] = true;
    imgui.frame(wb, t += 0.1);
    io.KeysDown[257] = false;
    imgui.frame(wb, t += 0.1);
  }
}
}  // namespace

TEST(UnsavedChanges, SaveOfAnUntitledGaitNeverWritesOverTheFileBeingOpened) {
  // Before the fix, "Save" saved the untitled gait to the Gait panel's path, which the drop (or
  // the Open chooser) had already set to the incoming file: that file was overwritten.
  HeadlessImGui imgui;
  gui::Workbench wb;
  wb.dialog.chooser = gui::Chooser::typed;
  const auto dir = test_support::fresh_temp_dir("gaittrust_unsaved_untitled");
  wb.ui.last_folder = dir.string();
  const std::string victim = (dir / "victim.gait.json").string();
  write(victim, slurp(kGaitsDir + "sidewind.gait.json"));
  const std::string victim_bytes = slurp(victim);
  double t = 0.0;
  wb.actions.push(gui::action::NewFromPreset{"slither"});
  wb.actions.push(gui::action::SetValue{"lateral.amplitude_rad", 0.9, t, ""});
  imgui.frame(wb, t += 0.1);
  ASSERT_TRUE(wb.doc.path().empty());
  ASSERT_TRUE(wb.doc.dirty());
  const std::string typed_before = wb.fields.gait_path;

  wb.actions.push(gui::action::DropFiles{{victim}});
  for (int i = 0; i < 3; ++i) imgui.frame(wb, t += 0.1);
  ASSERT_TRUE(wb.asking_about_unsaved_changes());
  EXPECT_EQ(wb.fields.gait_path, typed_before);  // not the incoming file before the answer
  wb.actions.push(gui::action::AnswerUnsaved{gui::action::AnswerUnsaved::Choice::save});
  imgui.frame(wb, t += 0.1);
  EXPECT_EQ(slurp(victim), victim_bytes);
  ASSERT_TRUE(wb.dialog.asking());  // a file for the untitled gait is asked for
  EXPECT_EQ(wb.dialog.purpose(), gui::FilePurpose::save_as);
  EXPECT_FALSE(wb.asking_about_unsaved_changes());

  // Cancelling that chooser asks the question again; nothing is written or opened.
  ImGuiIO& io = ImGui::GetIO();
  io.KeyMap[ImGuiKey_Escape] = 256;
  for (int i = 0; i < 10 && wb.dialog.asking(); ++i) {
    io.KeysDown[256] = true;
    imgui.frame(wb, t += 0.1);
    io.KeysDown[256] = false;
    imgui.frame(wb, t += 0.1);
  }
  imgui.frame(wb, t += 0.1);
  EXPECT_TRUE(wb.asking_about_unsaved_changes());
  EXPECT_TRUE(wb.doc.path().empty());
  EXPECT_EQ(slurp(victim), victim_bytes);

  // Save again, choose a new file: the gait is saved there, then the dropped file opens.
  wb.actions.push(gui::action::AnswerUnsaved{gui::action::AnswerUnsaved::Choice::save});
  imgui.frame(wb, t += 0.1);
  ASSERT_TRUE(wb.dialog.asking());
  const std::string mine = (dir / "mine.gait.json").string();
  wb.dialog.typed_path = mine;
  press_enter_in_chooser(imgui, wb, t);
  for (int i = 0; i < 3; ++i) imgui.frame(wb, t += 0.1);
  EXPECT_EQ(slurp(victim), victim_bytes);
  ASSERT_TRUE(std::filesystem::exists(mine)) << wb.status << wb.message;
  EXPECT_EQ(io::read_gait_file(mine).lateral.amplitude_rad, 0.9);
  EXPECT_EQ(wb.doc.path(), victim);
  EXPECT_FALSE(wb.asking_about_unsaved_changes());
  EXPECT_FALSE(wb.doc.dirty());
}

TEST(Layout, ReplayPanelStaysInFrontOfThePanelsItCoversAfterAResetAndANewScale) {
  // A review saw the 3D view, Deviation and Trust drawn over the replay panel after View > UI
  // scale and Reset layout in the real window. This headless run does not reproduce that (it
  // passes without the raise too: SetUiScale alone leaves the window's layout_scale as it was,
  // see the next test): it holds the property, not the regression.
  HeadlessImGui imgui;
  gui::Workbench wb;
  double t = 0.0;
  ASSERT_TRUE(open_replay_on_a_tum_run(imgui, wb, t));
  EXPECT_TRUE(front_of("Replay", "3D view"));
  // Focus another panel, as a click would, then change the scale and reset the layout.
  ImGui::FocusWindow(ImGui::FindWindowByName("Deviation"));
  wb.actions.push(gui::action::SetUiScale{1.5});
  for (int i = 0; i < 3; ++i) imgui.frame(wb, t += 0.1);
  wb.actions.push(gui::action::SetUiScale{1.0});
  wb.actions.push(gui::action::ResetLayout{});
  for (int i = 0; i < 3; ++i) imgui.frame(wb, t += 0.1);
  for (const char* other : {"3D view", "Deviation", "Trust"}) {
    EXPECT_TRUE(front_of("Replay", other)) << other;
  }
  // A new input brings it to the front as well.
  ImGui::FocusWindow(ImGui::FindWindowByName("Trust"));
  imgui.frame(wb, t += 0.1);
  wb.actions.push(gui::action::DropFiles{{kTestData + "intel.g2o"}});
  for (int i = 0; i < 3; ++i) imgui.frame(wb, t += 0.1);
  EXPECT_TRUE(front_of("Replay", "Trust"));
}

TEST(Layout, PanelsCoveredByTheReplayPanelFollowANewScaleAndStayBehindIt) {
  // Under xvfb with real input (gui_input_test.sh replay-front), a new UI scale put the 3D view,
  // Deviation and Trust over the replay panel at their old places: the reset that a new scale
  // does skipped them (not drawn while covered), and a panel that begins again after frames
  // without it is brought to the front by ImGui. The window's new scale, as main_gui.cpp sets it.
  HeadlessImGui imgui;
  gui::Workbench wb;
  double t = 0.0;
  ASSERT_TRUE(open_replay_on_a_tum_run(imgui, wb, t));
  ASSERT_FALSE(drawn("3D view"));  // covered: not drawn
  ImGui::GetIO().DisplaySize = ImVec2(1920, 1200);
  wb.layout_scale = 1.5f;
  for (int i = 0; i < 4; ++i) imgui.frame(wb, t += 0.1);
  const float left_w = 370.0f * 1.5f;  // the Gait panel's width at this scale (workbench.cpp)
  for (const char* other : {"3D view", "Deviation", "Trust"}) {
    EXPECT_TRUE(front_of("Replay", other)) << other;
    const ImGuiWindow* w = ImGui::FindWindowByName(other);
    ASSERT_TRUE(w) << other;
    EXPECT_GE(w->Pos.x, left_w - 0.5f) << other << " left at its old place";
  }
  EXPECT_NEAR(ImGui::FindWindowByName("Replay")->Pos.x, left_w, 0.5f);
  // The replay panel made smaller by hand: the panels it no longer covers are drawn again,
  // behind it.
  ImGui::SetWindowSize("Replay", ImVec2(500, 400));
  for (int i = 0; i < 4; ++i) imgui.frame(wb, t += 0.1);
  EXPECT_TRUE(drawn("3D view"));
  for (const char* other : {"3D view", "Deviation", "Trust"}) {
    EXPECT_TRUE(front_of("Replay", other)) << other;
  }
}
