// Nothing lost at start or at quit (issue 20 §1, §3): the last session's
// unsaved changes offered back before a file from the command line opens, Discard that discards,
// recent files listed once (the key queue that splits a tap over frames: test_key_event_queue.cpp).
// The same paths with real X input: gui_input_test.sh recover-*, discard-quit.
#include <gtest/gtest.h>

#include <filesystem>
#include <gaittrust/error.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/io/session_file.hpp>
#include <gaittrust/text/atomic_file.hpp>

#include "../support/scratch_files.hpp"
#include "../support/shared_helpers.hpp"
#include "gui/session.hpp"
#include "gui/workbench.hpp"
#include "headless_imgui.hpp"

using namespace gaittrust;
using gaittrust::headless::HeadlessImGui;
using ::test_support::fresh_dir;
using ::test_support::slurp;

using test_support::kGaitsDir;

namespace {

// A session as the workbench leaves it when killed with an edit of sidewind (light theme).
struct Crashed {
  std::filesystem::path dir;
  std::string session, sidewind, slither;
  double edited = 0.0;
};
Crashed crash_with_an_edit(const char* name) {
  Crashed c;
  c.dir = fresh_dir(name);
  c.session = (c.dir / "last.session.json").string();
  c.sidewind = (c.dir / "sidewind.gait.json").string();
  c.slither = (c.dir / "slither.gait.json").string();
  std::filesystem::copy_file(kGaitsDir + "sidewind.gait.json", c.sidewind);
  std::filesystem::copy_file(kGaitsDir + "slither.gait.json", c.slither);
  gui::Workbench wb;
  wb.open_now(c.sidewind);
  wb.doc.set_value("lateral.amplitude_rad", 1.25, 0.0);
  c.edited = wb.doc.gait().lateral.amplitude_rad;
  wb.ui.theme = gui::Theme::light;
  gui::SessionAutosave(c.session).flush(wb);
  return c;
}

}  // namespace

TEST(SessionRecovery, AFileArgumentWaitsForTheQuestionAndNothingIsWrittenBefore) {
  const Crashed c = crash_with_an_edit("gaittrust_recovery_wait_test");
  const std::string before = slurp(c.session);
  HeadlessImGui imgui;
  gui::Workbench wb;
  gui::open_at_start(c.session, c.slither, wb);
  EXPECT_EQ(wb.pending(), gui::Workbench::Pending::recovered_edit);
  EXPECT_EQ(wb.pending_path(), c.slither);
  EXPECT_EQ(wb.doc.path(), c.sidewind);  // the edit is what shows while it asks
  EXPECT_TRUE(wb.doc.dirty());
  gui::SessionAutosave autosave(c.session);
  for (double t = 0.0; t < 3.0; t += 0.1) {
    imgui.frame(wb, t);
    autosave.after_frame(wb, t);
  }
  EXPECT_TRUE(wb.asking_about_unsaved_changes());
  // Quitting unanswered leaves the session as it was: the next start asks again.
  wb.request_quit();
  imgui.frame(wb, 3.0);
  EXPECT_TRUE(wb.quit_confirmed());
  autosave.flush(wb);
  EXPECT_EQ(slurp(c.session), before);
  std::filesystem::remove_all(c.dir);
}

TEST(SessionRecovery, EachAnswerKeepsOrAsksAboutTheEdit) {
  using Choice = gui::action::AnswerUnsaved::Choice;
  for (const Choice choice : {Choice::cancel, Choice::keep_recovery_file, Choice::discard}) {
    SCOPED_TRACE(static_cast<int>(choice));
    const Crashed c = crash_with_an_edit("gaittrust_recovery_answer_test");
    HeadlessImGui imgui;
    gui::Workbench wb;
    gui::open_at_start(c.session, c.slither, wb);
    wb.actions.push(gui::action::AnswerUnsaved{choice});
    imgui.frame(wb, 0.0);
    EXPECT_EQ(wb.pending(), gui::Workbench::Pending::none);
    EXPECT_EQ(wb.ui.theme, gui::Theme::light);  // the rest of the session survives
    if (choice == Choice::cancel) {
      EXPECT_EQ(wb.doc.path(), c.sidewind);
      EXPECT_DOUBLE_EQ(wb.doc.gait().lateral.amplitude_rad, c.edited);
      EXPECT_TRUE(wb.doc.dirty());
    } else {
      EXPECT_EQ(wb.doc.path(), c.slither);
      EXPECT_FALSE(wb.doc.dirty());
      EXPECT_EQ(wb.doc.recent_files().front(), c.slither);
    }
    if (choice == Choice::keep_recovery_file) {
      // Second in the recent files, and opening it brings the edit back, unsaved.
      ASSERT_GE(wb.doc.recent_files().size(), 2u);
      const std::string recovery = wb.doc.recent_files()[1];
      EXPECT_EQ(recovery, wb.recovery_file());
      EXPECT_EQ(std::filesystem::path(recovery).parent_path(), c.dir / "recovered");
      wb.request_open(recovery);
      imgui.frame(wb, 0.1);
      EXPECT_EQ(wb.doc.path(), c.sidewind);
      EXPECT_DOUBLE_EQ(wb.doc.gait().lateral.amplitude_rad, c.edited);
      EXPECT_TRUE(wb.doc.dirty());
    }
    // Answered: the autosave writes again.
    gui::SessionAutosave(c.session).flush(wb);
    EXPECT_EQ(io::read_session_file(c.session).gait_path,
              choice == Choice::discard ? "slither.gait.json" : "sidewind.gait.json");
    std::filesystem::remove_all(c.dir);
  }
}

TEST(SessionRecovery, NoEditMeansNoQuestionAndTheSessionSurvivesTheFile) {
  const auto dir = fresh_dir("gaittrust_recovery_clean_test");
  const std::string session = (dir / "last.session.json").string();
  gui::Workbench before;
  before.open_now(kGaitsDir + "sidewind.gait.json");
  before.ui.theme = gui::Theme::light;
  before.ui.last_folder = "/tmp";
  gui::SessionAutosave(session).flush(before);
  gui::Workbench wb;
  gui::open_at_start(session, kGaitsDir + "slither.gait.json", wb);
  EXPECT_EQ(wb.pending(), gui::Workbench::Pending::none);
  EXPECT_EQ(wb.doc.path(), kGaitsDir + "slither.gait.json");
  EXPECT_EQ(wb.ui.theme, gui::Theme::light);
  EXPECT_EQ(wb.ui.last_folder, "/tmp");
  EXPECT_EQ(wb.doc.recent_files(), (std::vector<std::string>{kGaitsDir + "slither.gait.json",
                                                             kGaitsDir + "sidewind.gait.json"}));
  // A FILE that does not read ends the start before the session is touched.
  EXPECT_THROW(gui::open_at_start(session, (dir / "missing.gait.json").string(), wb), InputError);
  std::filesystem::remove_all(dir);
}

TEST(SessionRecovery, DiscardOnQuitDiscards) {
  const auto dir = fresh_dir("gaittrust_discard_quit_test");
  const std::string session = (dir / "last.session.json").string();
  HeadlessImGui imgui;
  gui::Workbench wb;
  wb.open_now(kGaitsDir + "sidewind.gait.json");
  const Gait saved = wb.doc.gait();
  wb.doc.set_value("lateral.amplitude_rad", 1.25, 0.0);
  wb.request_quit();
  imgui.frame(wb, 0.0);
  wb.actions.push(gui::action::AnswerUnsaved{gui::action::AnswerUnsaved::Choice::discard});
  imgui.frame(wb, 0.1);
  EXPECT_TRUE(wb.quit_confirmed());
  gui::SessionAutosave(session).flush(wb);
  const io::Session s = io::read_session_file(session);
  EXPECT_FALSE(s.gait_unsaved);
  EXPECT_EQ(s.gait, saved);
  gui::Workbench next;
  EXPECT_TRUE(gui::restore_session(session, next));
  EXPECT_FALSE(next.doc.dirty());
  std::filesystem::remove_all(dir);
}

TEST(Document, RecentFilesAreListedOnceByAbsolutePath) {
  const auto dir = fresh_dir("gaittrust_recent_test");
  std::filesystem::copy_file(kGaitsDir + "sidewind.gait.json", dir / "g.gait.json");
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  gui::Document doc;
  doc.open("g.gait.json");
  doc.open((dir / "g.gait.json").string());
  doc.open("./g.gait.json");
  std::filesystem::current_path(cwd);
  EXPECT_EQ(doc.recent_files(), std::vector<std::string>{(dir / "g.gait.json").string()});
  // A session's list (written by hand, or by an older workbench) is cleaned the same way.
  doc.set_recent_files({"/a/b.gait.json", "/a/./b.gait.json", "/a/c/../b.gait.json"});
  EXPECT_EQ(doc.recent_files(), std::vector<std::string>{"/a/b.gait.json"});
  std::filesystem::remove_all(dir);
}

TEST(FileDialog, SaveAsAndEveryExportStartInTheGaitsFolder) {
  // Before the fix they started in the last folder a file was chosen in (or the working folder),
  // wherever the gait's file was.
  const auto dir = fresh_dir("gaittrust_dialog_folder_test");
  std::filesystem::create_directories(dir / "gaits");
  std::filesystem::create_directories(dir / "elsewhere");
  const std::string gait = (dir / "gaits" / "g.gait.json").string();
  std::filesystem::copy_file(kGaitsDir + "sidewind.gait.json", gait);
  // The path the typed-path dialog proposes for `purpose`, in a workbench of its own (the open
  // dialog's field keeps what it holds while it is open).
  auto proposed_for = [&](gui::FilePurpose purpose) {
    HeadlessImGui imgui;
    gui::Workbench wb;
    wb.dialog.chooser = gui::Chooser::typed;
    wb.open_now(gait);
    wb.ui.last_folder = (dir / "elsewhere").string();
    wb.actions.push(gui::action::ChooseFile{purpose});
    imgui.frame(wb, 0.0);
    EXPECT_TRUE(wb.dialog.asking());
    return wb.dialog.typed_path;
  };
  using P = gui::FilePurpose;
  const std::vector<std::pair<P, std::string>> proposed{{P::save_as, "g.gait.json"},
                                                        {P::export_trust, "trust.json"},
                                                        {P::export_figure, "sidewind.png"},
                                                        {P::export_curve_csv, "sidewind.curve.csv"},
                                                        {P::export_plot_png, "sidewind.plot.png"},
                                                        {P::export_plot_csv, "sidewind.plot.csv"}};
  for (const auto& [purpose, name] : proposed) {
    EXPECT_EQ(proposed_for(purpose), (dir / "gaits" / name).string());
  }
  // Reading still starts where the last file was chosen.
  EXPECT_EQ(proposed_for(P::load_overlay), (dir / "elsewhere").string() + "/");
}
