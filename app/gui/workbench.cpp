#include "gui/workbench.hpp"

#include <imgui.h>
#include <imgui_internal.h>  // the window's content extent, for scrolled tab rows

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <gaittrust/error.hpp>
#include <gaittrust/io/curve_csv.hpp>
#include <gaittrust/io/session_file.hpp>
#include <gaittrust/io/urdf_robot.hpp>
#include <gaittrust/model/chain_curve.hpp>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/render/figure.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <gaittrust/timing/timing.hpp>
#include <utility>

#include "gui/dropped_file.hpp"
#include "gui/panels/panels.hpp"
#include "gui/session.hpp"
#include "gui/ui_theme.hpp"

namespace gaittrust::gui {

namespace {

// The Gait and Trust panels' widths at scale 1 (px; their contents are laid out for them).
constexpr float kLeftWidth = 370.0f;
constexpr float kRightWidth = 360.0f;
// The least width, in font heights, that the 3D view and the plot get between them; narrower
// (a large UI scale in a small window), they and the Trust panel become tabs of one panel.
constexpr float kCentreMinEm = 20.0f;
// The replay panel beside the Gait panel needs its controls column and a view: narrower, it
// takes the whole width.
constexpr float kReplayMinEm = 44.0f;

// Document::set_value names "--set" as the source of a rejected value; an edit made by another
// option (--drag) must name that option instead.
InputError blamed_on(const InputError& e, const std::string& origin) {
  const std::string& source = e.source();
  if (source.rfind("--set", 0) != 0) {
    return e;
  }
  return e.with_source(origin + source.substr(5));
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// A session by its name, else by its content (a file that cannot be told is opened as a gait,
// whose reader then names what is wrong).
bool is_session(const std::string& path) {
  if (ends_with(path, ".session.json")) {
    return true;
  }
  try {
    return classify_dropped_file(path) == DroppedKind::session;
  } catch (const InputError&) {
    return false;
  }
}

// Ground truth, when several trajectories are dropped together, is the one that says so.
bool named_as_groundtruth(const std::string& path) {
  const std::string name = std::filesystem::path(path).filename().string();
  return name.find("groundtruth") != std::string::npos ||
         name.find("ground_truth") != std::string::npos;
}

// The theme's ImGui style, made in a context of its own: an export may run where no ImGui
// context is current (the tests' headless workbench) or inside the frame of one.
ImGuiStyle theme_style(Theme theme) {
  ImGuiContext* previous = ImGui::GetCurrentContext();
  ImGuiContext* ctx = ImGui::CreateContext();
  ImGui::SetCurrentContext(ctx);
  apply_style(theme, 1.0);
  const ImGuiStyle style = ImGui::GetStyle();
  ImGui::DestroyContext(ctx);
  ImGui::SetCurrentContext(previous);
  return style;
}

// A tab of a row whose tabs scroll where they do not fit (the tabbed arrangement): ImGui counts
// the whole row as the window's content width, which reads as widgets past its edge (the probe's
// layout audit), though the row shows only the window's width and its arrows reach the rest. The
// row's part past the edge is taken back before the tab's contents, whose own width still counts.
bool begin_tab(const char* name, ImGuiTabItemFlags flags = 0) {
  ImGuiWindow* w = ImGui::GetCurrentWindow();
  const float before = w->DC.CursorMaxPos.x;
  const bool selected = ImGui::BeginTabItem(name, nullptr, flags);
  w->DC.CursorMaxPos.x = std::max(before, std::min(w->DC.CursorMaxPos.x, w->WorkRect.Max.x));
  return selected;
}

}  // namespace

Workbench::Workbench() {
  recompute();
}

void Workbench::recompute() {
  take_joint_log_readout();
  take_optimize_progress();
  const bool robot_changed = std::exchange(robot_changed_, false);
  if (computed_revision_ != doc.revision() || robot_changed) {
    const auto t0 = std::chrono::steady_clock::now();
    if (robot_active()) {
      compute_curve(doc.gait(), robot, doc.rule().samples, curve);
    } else {
      compute_curve(doc.gait(), doc.rule().samples, workspace_, curve);
    }
    table = make_trust_table(curve, doc.rule(), doc.gait().name);
    minima = local_minima(curve);
    curve_compute_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    int best = 0, worst = 0;
    for (int i = 0; i < curve.samples; ++i) {
      if (curve.deviation_deg[i] < curve.deviation_deg[best]) {
        best = i;
      }
      if (curve.deviation_deg[i] > curve.deviation_deg[worst]) {
        worst = i;
      }
    }
    aligned_pose = pose_at(curve.phase(best));
    deviated_pose = pose_at(curve.phase(worst));
    computed_revision_ = doc.revision();
    posed_phase_ = -1.0;
  }
  if (robot_changed) {
    timing.compute(doc.gait().name, curve, table, doc.timing());  // same revision, new curve
  }
  timing.update(computed_revision_, doc.gait().name, curve, table, doc.timing());
  compare_joint_log_with_gait();
  request_locomotion();
  locomotion.poll();
  optimizer.score_current(doc.gait(), doc.revision());
  update_poses();
}

// A run when the gait, the robot or the timing it follows changed: an edit cancels the running
// run at once and the new one starts when the inputs have settled (a slider drag changes them
// every frame; measured, starting a run per frame cost some 10 ms of CPU each on this machine's
// two cores, which the frames' rasteriser needs). The UI thread never waits on a run.
void Workbench::request_locomotion(bool now) {
  if (!locomotion_physics_built()) {
    return;
  }
  LocomotionInputs in{doc.gait(), robot_active() ? robot : nullptr,
                      view.locomotion_timed ? timing.table() : std::nullopt};
  if (locomotion_requested_ && *locomotion_requested_ == in) {
    locomotion_pending_ = false;
    return;
  }
  if (!locomotion_seen_ || !(*locomotion_seen_ == in)) {
    locomotion_seen_ = in;
    locomotion_seen_since_s_ = frame_s_;
    locomotion.cancel();
    locomotion_requested_.reset();  // its run will not finish: asked again even for these inputs
  }
  locomotion_pending_ = true;
  if (!now && frame_s_ - locomotion_seen_since_s_ < kLocomotionSettle_s) {
    return;
  }
  LocomotionRequest r;
  r.gait = in.gait;
  r.robot = in.robot;
  r.timing = in.timing ? std::make_shared<const TimingTable>(*in.timing) : nullptr;
  r.cycles = kLocomotionCycles;
  locomotion.request(std::move(r));
  locomotion_requested_ = std::move(in);
  locomotion_pending_ = false;
}

void Workbench::finish_locomotion_now() {
  recompute();
  request_locomotion(true);
  locomotion.finish_now();
}

std::optional<std::size_t> Workbench::physics_sample() const {
  const auto& r = locomotion.result();
  if (!r || r->time_s.empty()) {
    return std::nullopt;
  }
  const auto at = std::lower_bound(r->time_s.begin(), r->time_s.end(), view.physics_time_s);
  return std::min(static_cast<std::size_t>(at - r->time_s.begin()), r->time_s.size() - 1);
}

void Workbench::update_poses() {
  if (posed_phase_ == view.phase) {
    return;
  }
  pose = pose_at(view.phase);
  posed_phase_ = view.phase;
}

void Workbench::open_now(const std::string& path) {
  doc.open(path);
  fields.gait_path = path;
  if (!doc.gait().robot.source.empty()) {
    // The gait names its robot (robot.urdf, relative to the gait file): evaluated on it.
    robot = io::load_gait_robot(doc.gait(), path, {});
    // As a path from here (the gait names it relative to its file): the session stores it.
    robot_path = (std::filesystem::path(path).parent_path() / doc.gait().robot.source.urdf)
                     .lexically_normal()
                     .string();
    robot_changed_ = true;
  }
}

double Workbench::ui_scale() const {
  return effective_ui_scale(ui, monitor_scale);
}

void Workbench::open_document(const std::string& path) {
  if (is_session(path)) {
    apply_session(io::read_session_file(path), path, *this);
    status = "opened session " + path;
  } else {
    open_now(path);
    status = "opened " + path;
  }
}

void Workbench::report_error(const std::string& what) {
  status = what;
  // Several errors of one frame (a drop of many files) are listed together.
  message = message.empty() ? what : message + "\n" + what;
}

// ---- the one action path ----

void Workbench::apply_actions(OnError on_error) {
  for (const Action& a : actions.take()) {
    try {
      apply(a);
    } catch (const std::exception& e) {
      if (on_error == OnError::rethrow) {
        throw;
      }
      report_error(e.what());
    }
  }
}

void Workbench::apply(const Action& a) {
  std::visit([this](const auto& x) { apply_one(x); }, a);
}

void Workbench::apply_one(const action::SetValue& a) {
  try {
    doc.set_value(a.key, a.value, a.now_s);
  } catch (const InputError& e) {
    if (a.origin.empty()) {
      throw;
    }
    throw blamed_on(e, a.origin);
  }
}

void Workbench::apply_one(const action::SetGait& a) {
  doc.set_gait(a.gait);
}

void Workbench::apply_one(const action::SetRule& a) {
  doc.set_rule(a.rule);
}

void Workbench::apply_one(const action::ResetToPreset&) {
  if (const auto preset = find_preset(doc.gait().name)) {
    doc.set_gait(*preset);
  }
}

void Workbench::apply_one(const action::Undo&) {
  if (doc.undo()) {
    status = "undo";
  }
}

void Workbench::apply_one(const action::Redo&) {
  if (doc.redo()) {
    status = "redo";
  }
}

void Workbench::apply_one(const action::Open& a) {
  if (doc.dirty()) {
    pending_ = Pending::open;
    pending_path_ = a.path;
    return;
  }
  open_document(a.path);
}

void Workbench::apply_one(const action::Save& a) {
  apply_one(action::SaveAs{doc.path().empty() ? a.fallback_path : doc.path()});
}

void Workbench::apply_one(const action::SaveAs& a) {
  doc.save_as(a.path);
  status = "saved " + doc.path();
  if (std::exchange(saving_before_pending_, false)) {
    go_on_with_pending();
  }
}

void Workbench::apply_one(const action::ExportTrust& a) {
  recompute();
  io::write_trust_file(a.path, table, a.format);
  last_export = a.path;
  status = "exported " + a.path;
}

void Workbench::apply_one(const action::ExportTiming& a) {
  recompute();
  if (!timing.table()) {
    throw InputError("export", a.path, "expected a timing to export (" + timing.message() + ")");
  }
  io::write_timing_file(a.path, *timing.table(), a.format);
  last_export = a.path;
  status = "exported " + a.path;
}

void Workbench::apply_one(const action::LoadOverlay& a) {
  overlay = io::read_trust_file(a.path);
  overlay_path = a.path;
  status = "overlay " + a.path;
}

void Workbench::apply_one(const action::ClearOverlay&) {
  overlay.reset();
}

void Workbench::apply_one(const action::LoadRecordedCurve& a) {
  recorded_curve = io::read_curve_csv(a.path);  // InputError names the file and line
  recorded_curve_path = a.path;
  status = "recorded curve " + a.path;
}

void Workbench::apply_one(const action::ClearRecordedCurve&) {
  recorded_curve.reset();
  recorded_curve_path.clear();
}

void Workbench::apply_one(const action::LoadRobot& a) {
  // InputError names the file and the link or joint, or both joint counts.
  auto chain = std::make_shared<const RobotChain>(io::read_urdf_robot(a.path, {}));
  check_joint_count(doc.gait(), *chain, a.path);
  robot = std::move(chain);
  robot_path = a.path;
  robot_changed_ = true;  // the curve and poses again, on the robot
  status = "robot " + a.path + " (" + robot->name + ")";
}

void Workbench::apply_one(const action::ClearRobot&) {
  robot.reset();
  robot_path.clear();
  robot_changed_ = true;
  status = "the built-in chain";
}

RobotChain Workbench::current_chain() const {
  return robot_active() ? *robot : builtin_chain(doc.gait().robot);
}

void Workbench::apply_one(const action::LoadJointLog& a) {
  // Copies for the job: the document may change while it runs (the readout is compared with the
  // gait of the finishing frame).
  joint_log_job_ = std::async(std::launch::async, [path = a.path, gait = doc.gait(),
                                                   chain = current_chain(), t0 = gait_t0_s()] {
    return read_joint_log_readout(path, gait, chain, t0);
  });
  joint_log_path = a.path;
  status = "joint log " + a.path + ": fitting...";
}

void Workbench::take_joint_log_readout() {
  if (!joint_log_job_.valid() ||
      joint_log_job_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
    return;
  }
  try {
    use_joint_log_readout(joint_log_job_.get());  // InputError names the log's file (and line)
  } catch (const InputError& e) {
    joint_log_path = joint_log ? joint_log->path : "";
    report_error(e.what());
  }
}

void Workbench::finish_joint_log_now() {
  if (joint_log_job_.valid()) {
    use_joint_log_readout(joint_log_job_.get());
  }
}

void Workbench::use_joint_log_readout(JointLogReadout readout) {
  joint_log = std::move(readout);
  recorded_curve = joint_log->curve;
  recorded_curve_path = joint_log->path;
  joint_log_revision_ = -1;  // compared with the gait of this frame
  char text[160];
  std::snprintf(text, sizeof text, ": amplitude ratio %.3f .. %.3f, lag %.3f .. %.3f s (%.0f ms)",
                joint_log->ratio_min, joint_log->ratio_max, joint_log->lag_min_s,
                joint_log->lag_max_s, joint_log->compute_ms);
  status = "joint log " + joint_log->path + text;
}

void Workbench::compare_joint_log_with_gait() {
  if (!joint_log || joint_log_revision_ == doc.revision()) {
    return;
  }
  joint_log_revision_ = doc.revision();
  if (doc.gait().robot.joints == joint_log->log.joints) {
    compare_readout_with(*joint_log, doc.gait(), current_chain(), gait_t0_s());
  }
}

std::optional<double> Workbench::gait_t0_s() const {
  if (timed_gait_ && timed_gait_->first == doc.gait()) {
    return timed_gait_->second;
  }
  return std::nullopt;
}

void Workbench::apply_one(const action::ClearJointLog&) {
  joint_log.reset();
  joint_log_path.clear();
  recorded_curve.reset();
  recorded_curve_path.clear();
}

void Workbench::apply_one(const action::UseFittedGait&) {
  if (!joint_log) {
    throw InputError("Use fitted gait", "", "expected a joint log (File > Open joint log...)");
  }
  Gait g = joint_log->fit.gait;
  g.name = doc.gait().name + "-fit";
  g.description = "Fitted by gait fit to " + joint_log->path;
  g.robot.source = doc.gait().robot.source;
  doc.set_gait(g);  // one undo step
  timed_gait_ = std::pair{doc.gait(), joint_log->fit.t0_s};
  status = "the gait fitted to " + joint_log->path + " (Ctrl+Z restores the gait)";
}

void Workbench::apply_one(const action::StartOptimize& a) {
  // The search sees copies: the document may change while it runs (the front stays the run's).
  optimizer.start(
      OptimizeModel::spec_of(a.settings, doc.gait(), doc.rule(), robot_active() ? robot : nullptr));
  status = "optimise: searching from " + doc.gait().name + "...";
}

void Workbench::apply_one(const action::CancelOptimize&) {
  optimizer.cancel();
}

void Workbench::apply_one(const action::UseFrontGait& a) {
  doc.set_gait(a.gait);  // one undo step
  status = "optimise: " + a.what + " (Ctrl+Z restores the gait)";
}

void Workbench::take_optimize_progress() {
  if (!optimizer.poll()) {
    return;
  }
  char text[160];
  switch (optimizer.state()) {
    case OptimizeModel::State::finished:
      std::snprintf(text, sizeof text,
                    "optimise: %zu evaluations in %.2f s, %zu gaits on the front",
                    optimizer.snapshot().evaluations, optimizer.elapsed_s(),
                    optimizer.snapshot().front.size());
      status = text;
      break;
    case OptimizeModel::State::cancelled:
      std::snprintf(text, sizeof text, "optimise: cancelled after %zu evaluations",
                    optimizer.snapshot().evaluations);
      status = text;
      break;
    default:
      report_error(optimizer.message());
      break;
  }
}

bool Workbench::robot_active() const {
  return robot && robot->joint_count() == doc.gait().robot.joints;
}

GaitPose Workbench::pose_at(double phase) const {
  return robot_active() ? evaluate_pose(doc.gait(), *robot, phase)
                        : evaluate_pose(doc.gait(), phase);
}

void Workbench::apply_one(const action::Quit&) {
  if (session_on_hold()) {
    // Unanswered: the session file still holds the unsaved changes; the next start asks again.
    quit_confirmed_ = true;
    return;
  }
  if (doc.dirty()) {
    pending_ = Pending::quit;
  } else {
    quit_confirmed_ = true;
  }
}

void Workbench::apply_one(const action::AnswerUnsaved& a) {
  using Choice = action::AnswerUnsaved::Choice;
  if (pending_ == Pending::none) {
    return;
  }
  if (a.choice == Choice::cancel) {
    if (pending_ == Pending::recovered_edit) {
      status = "restored the last session's unsaved changes; " + pending_path_ +
               " not opened (File > Open)";
    }
    pending_ = Pending::none;
    return;
  }
  if (a.choice == Choice::keep_recovery_file) {
    keep_recovery_file();  // throws (the question stays) when it cannot be written
  }
  if (a.choice == Choice::discard && pending_ == Pending::quit) {
    // Discard must discard: the session saved on exit would otherwise bring the edit back.
    doc.discard_changes();
  }
  if (a.choice == Choice::save) {
    if (doc.path().empty()) {
      // Never the typed path: a chosen or dropped file may already stand there, and saving the
      // untitled gait over it would lose that file.
      saving_before_pending_ = true;
      dialog.ask(FilePurpose::save_as, initial_path_for(FilePurpose::save_as));
      return;
    }
    // A failed save keeps the question open: the dialog shows again with the message.
    apply_one(action::Save{doc.path()});
  }
  go_on_with_pending();
}

void Workbench::ask_about_recovered_edit(const std::string& then_open,
                                         const std::string& recovery_dir) {
  pending_ = Pending::recovered_edit;
  pending_path_ = then_open;
  recovery_dir_ = recovery_dir;
}

// The unsaved changes as a session of their own (absolute paths: it lives in another folder than
// the session it came from), named after the gait and the time, listed in Open recent.
void Workbench::keep_recovery_file() {
  if (recovery_dir_.empty()) {
    throw OutputError("recovery file: no folder for it (no home directory)");
  }
  std::filesystem::create_directories(recovery_dir_);
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  const std::string name = doc.gait().name.empty() ? "gait" : doc.gait().name;
  const std::string path =
      (std::filesystem::path(recovery_dir_) / (name + "-" + stamp + ".session.json")).string();
  io::write_session_file(path, session_of(*this));
  recovery_file_ = path;
}

void Workbench::go_on_with_pending() {
  const Pending what = std::exchange(pending_, Pending::none);
  if (what == Pending::quit) {
    quit_confirmed_ = true;
  } else if (what == Pending::new_document) {
    doc.start_new(*find_preset(pending_path_));
    status = "new gait from the preset " + pending_path_;
  } else {
    open_document(pending_path_);
    if (what == Pending::recovered_edit && !recovery_file_.empty()) {
      // Listed after the file just opened, so it is one click away.
      std::vector<std::string> recent = doc.recent_files();
      recent.insert(recent.begin() + 1, recovery_file_);
      doc.set_recent_files(recent);
      status = "opened " + pending_path_ + "; the last session's unsaved changes are in " +
               recovery_file_ + " (File > Open recent)";
    }
  }
}

// ---- menus, keys, dialogs and drops ----

void Workbench::apply_one(const action::NewFromPreset& a) {
  if (!find_preset(a.name)) {
    throw InputError("New from preset", "", "expected a preset name, got '" + a.name + "'");
  }
  if (doc.dirty()) {
    pending_ = Pending::new_document;
    pending_path_ = a.name;
    return;
  }
  doc.start_new(*find_preset(a.name));
  status = "new gait from the preset " + a.name;
}

std::string Workbench::initial_path_for(FilePurpose p) const {
  std::error_code ec;
  std::filesystem::path dir = ui.last_folder;
  // What is written (Save as, every export) starts beside the gait's file, where its figures and
  // tables belong; what is read starts where the last file was chosen.
  if (purpose_writes(p) && !doc.path().empty()) {
    dir = std::filesystem::absolute(doc.path(), ec).parent_path();
  }
  if (dir.empty() || !std::filesystem::is_directory(dir, ec)) {
    dir = std::filesystem::current_path(ec);
  }
  const std::string name = doc.gait().name.empty() ? "gait" : doc.gait().name;
  auto file = [&](const std::string& f) { return (dir / f).string(); };
  switch (p) {
    case FilePurpose::save_as:
      return file(doc.path().empty() ? name + ".gait.json"
                                     : std::filesystem::path(doc.path()).filename().string());
    case FilePurpose::export_trust:
      return file(std::filesystem::path(fields.export_path).filename().string());
    case FilePurpose::export_figure:
      return file(name + ".png");
    case FilePurpose::export_curve_csv:
      return file(name + ".curve.csv");
    case FilePurpose::export_plot_png:
      return file(name + ".plot.png");
    case FilePurpose::export_plot_csv:
      return file(name + ".plot.csv");
    default:
      return dir.string() + "/";
  }
}

void Workbench::apply_one(const action::ChooseFile& a) {
  dialog.ask(a.purpose, initial_path_for(a.purpose));
}

// The dialog's answer becomes its purpose's action, applied at the start of the next frame.
void Workbench::take_file_choice() {
  const auto choice = dialog.frame();
  if (!choice) {
    if (saving_before_pending_ && !dialog.asking()) {
      saving_before_pending_ = false;  // the chooser was cancelled: ask the question again
    }
    return;
  }
  const std::string& path = choice->path;
  std::error_code ec;
  const auto abs = std::filesystem::absolute(path, ec);
  if (!ec) {
    ui.last_folder = abs.parent_path().string();
  }
  switch (choice->purpose) {
    case FilePurpose::open:
      // The Gait panel's path follows once the file is open (open_now), not before the question.
      actions.push(action::Open{path});
      break;
    case FilePurpose::save_as:
      fields.gait_path = path;
      actions.push(action::SaveAs{path});
      break;
    case FilePurpose::export_trust:
      fields.export_path = path;
      fields.export_format = io::table_file_format_for_path(path);
      actions.push(action::ExportTrust{path, fields.export_format});
      break;
    case FilePurpose::export_figure:
      actions.push(action::ExportFigure{path});
      break;
    case FilePurpose::export_curve_csv:
      actions.push(action::ExportCurveCsv{path});
      break;
    case FilePurpose::load_overlay:
      fields.overlay_path = path;
      actions.push(action::LoadOverlay{path});
      break;
    case FilePurpose::load_recorded_curve:
      actions.push(action::LoadRecordedCurve{path});
      break;
    case FilePurpose::open_robot:
      actions.push(action::LoadRobot{path});
      break;
    case FilePurpose::open_joint_log:
      actions.push(action::LoadJointLog{path});
      break;
    case FilePurpose::open_replay:
    case FilePurpose::open_replay_folder:
      actions.push(action::OpenReplay{path, "", ""});
      break;
    case FilePurpose::export_plot_png:
    case FilePurpose::export_plot_csv:
      // The range in view when the file was chosen.
      actions.push(action::ExportPlot{path,
                                      choice->purpose == FilePurpose::export_plot_png
                                          ? action::PlotExportFormat::png
                                          : action::PlotExportFormat::csv,
                                      view.plot});
      break;
  }
}

void Workbench::apply_one(const action::ExportFigure& a) {
  render::FigureOptions fo;
  fo.phase = view.phase;
  fo.ghosts = view.ghosts;
  const auto png = render::encode_png(render::render_figure(doc.gait(), doc.rule(), fo));
  io::write_file_atomically(
      a.path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
  status = "exported the figure " + a.path;
}

void Workbench::apply_one(const action::ExportCurveCsv& a) {
  recompute();
  io::write_file_atomically(a.path, io::format_curve_csv(curve));
  status = "exported the curve " + a.path;
}

void Workbench::apply_one(const action::ExportPlot& a) {
  recompute();
  const double lo = a.view.x_min(0.0, 1.0), hi = a.view.x_max(0.0, 1.0);
  if (a.format == action::PlotExportFormat::csv) {
    io::write_file_atomically(a.path, io::format_curve_csv_range(curve, lo, hi));
    status = "exported the plot's phases " + std::to_string(lo) + " to " + std::to_string(hi) +
             " as CSV " + a.path;
    return;
  }
  // The figure's own plot, drawn by the same code in the same view (render/src/figure.cpp).
  render::FigureOptions fo;
  fo.view = render::FigureView::curve;
  fo.width = 1200;
  fo.height = 600;
  fo.phase = view.phase;
  fo.plot_view = a.view;
  fo.show_speed = view.show_speed;
  fo.overlay = overlay ? &*overlay : nullptr;
  // What the plot shows: its series as hidden from the legend, in the current theme.
  fo.plot_hidden = view.plot_hidden;
  const ImGuiStyle style = theme_style(ui.theme);
  fo.style = &style;
  const ThemeColors& colors = theme_colors(ui.theme);
  fo.plot_colors = {colors.plot_label, colors.plot_limit, colors.plot_cursor};
  const auto png = render::encode_png(render::render_figure(doc.gait(), doc.rule(), fo));
  io::write_file_atomically(
      a.path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
  status = "exported the plot's phases " + std::to_string(lo) + " to " + std::to_string(hi) +
           " as PNG " + a.path;
}

void Workbench::load_replay() {
  replay.open = true;
  recompute();
  const auto warnings = replay.load(table, doc.gait().temporal_freq_rad_s);
  status = "replay: loaded " + replay.files.input;
  for (const auto& w : warnings) {
    status += "; warning: " + w;
  }
}

void Workbench::apply_one(const action::OpenReplay& a) {
  ReplayFiles& f = replay.files;
  if (f.input != a.path) {
    // Stamps, phase log and ground truth belong to the input they came with: a new input starts
    // without them (a simulation folder brings its own), with the phase from the gait's rate.
    f.stamps.clear();
    f.groundtruth.clear();
    f.phase_log.clear();
    f.use_phase_log = false;
  }
  f.input = a.path;
  if (!a.groundtruth.empty()) {
    f.groundtruth = a.groundtruth;
  }
  if (!a.stamps.empty()) {
    f.stamps = a.stamps;
  }
  load_replay();
  if (!f.use_phase_log && !replay.model().is_simulation()) {
    status += "; phase from the gait's rate with t0 = " + std::to_string(f.t0_s) +
              " s (a phase log can be dropped or set in the panel)";
  }
}

void Workbench::apply_one(const action::SetReplayPhaseLog& a) {
  replay.files.phase_log = a.path;
  replay.files.use_phase_log = true;
  replay.open = true;
  if (replay.files.input.empty()) {
    status = "replay: phase log " + a.path + " (open a trajectory or graph next)";
    return;
  }
  load_replay();
}

void Workbench::apply_one(const action::ShowOptimizedReplay& a) {
  replay.set_show_optimized(a.shown);
}

void Workbench::apply_one(const action::DropFiles& a) {
  // Told by content; each becomes the action its menu item would queue, applied next frame in
  // this order: the document, the overlay, then the replay's phase log, ground truth and input.
  std::vector<Action> document, overlay, replay_actions;
  std::string input, phase_log, groundtruth, stamps;
  for (const std::string& path : a.paths) {
    try {
      switch (classify_dropped_file(path)) {
        case DroppedKind::gait:
        case DroppedKind::session:
          document.push_back(action::Open{path});
          break;
        case DroppedKind::trust_table:
          fields.overlay_path = path;
          overlay.push_back(action::LoadOverlay{path});
          break;
        case DroppedKind::curve_csv:
          overlay.push_back(action::LoadRecordedCurve{path});
          break;
        case DroppedKind::phase_log:
          phase_log = path;
          break;
        case DroppedKind::replay_input:
          (named_as_groundtruth(path) && a.paths.size() > 1 ? groundtruth : input) = path;
          break;
        case DroppedKind::replay_folder:
          input = path;
          break;
        case DroppedKind::replay_stamps:
          stamps = path;
          break;
        case DroppedKind::robot:
          document.push_back(action::LoadRobot{path});  // before a log dropped with it
          break;
        case DroppedKind::joint_log:
          overlay.push_back(action::LoadJointLog{path});
          break;
      }
    } catch (const InputError& e) {
      report_error(e.what());
    }
  }
  for (auto& x : document) actions.push(std::move(x));
  for (auto& x : overlay) actions.push(std::move(x));
  if (!input.empty()) {
    actions.push(action::OpenReplay{input, groundtruth, stamps});
  } else if (!groundtruth.empty() || (!stamps.empty() && !replay.files.input.empty())) {
    // Ground truth or times alone: for the run already open (or the next one's panel).
    actions.push(action::OpenReplay{replay.files.input.empty() ? groundtruth : replay.files.input,
                                    replay.files.input.empty() ? "" : groundtruth, stamps});
  } else if (!stamps.empty()) {
    replay.files.stamps = stamps;
    replay.open = true;
    status = "replay: stamps " + stamps + " (drop the KITTI poses with them)";
  }
  if (!phase_log.empty()) {
    actions.push(action::SetReplayPhaseLog{phase_log});
  }
}

void Workbench::apply_one(const action::TogglePlay&) {
  view.playing = !view.playing;
}

void Workbench::apply_one(const action::StepPhase& a) {
  view.phase = wrap_phase(view.phase + a.delta);
}

void Workbench::apply_one(const action::SetPhase& a) {
  view.phase = wrap_phase(a.to);
}

void Workbench::apply_one(const action::SetTheme& a) {
  ui.theme = a.theme;
}

void Workbench::apply_one(const action::SetUiScale& a) {
  if (a.scale != 0.0 && !(a.scale >= UiSettings::kMinScale && a.scale <= UiSettings::kMaxScale)) {
    throw InputError("UI scale", "", "expected 0 (the monitor's) or a factor in [0.5, 4]");
  }
  ui.ui_scale = a.scale;
}

void Workbench::apply_one(const action::MonitorScaleChanged& a) {
  if (std::isfinite(a.scale) && a.scale > 0.0) {
    monitor_scale = a.scale;
  }
}

void Workbench::apply_one(const action::ShowPanel& a) {
  PanelVisibility& p = ui.panels;
  switch (a.panel) {
    case Panel::gait:
      p.gait = a.shown;
      break;
    case Panel::view3d:
      p.view3d = a.shown;
      break;
    case Panel::deviation:
      p.deviation = a.shown;
      break;
    case Panel::trust:
      p.trust = a.shown;
      break;
    case Panel::status_bar:
      p.status_bar = a.shown;
      break;
    case Panel::replay:
      replay.open = a.shown;
      break;
  }
}

void Workbench::apply_one(const action::ResetLayout&) {
  ui.panels = PanelVisibility{};
  reset_layout_ = true;
}

void Workbench::apply_one(const action::ShowHelp& a) {
  (a.window == action::HelpWindow::shortcuts ? show_shortcuts : show_about) = a.shown;
}

void Workbench::apply_one(const action::DismissMessage&) {
  message.clear();
}

// ---- the frame ----

void Workbench::advance_playback(double dt_s) {
  const auto& run = locomotion.result();
  if (view.play_physics && run && !run->time_s.empty()) {
    // The simulated body's own clock, looping over the run; the phase (the plot's cursor) is
    // the run's at that time.
    if (view.playing) {
      view.physics_time_s =
          std::fmod(view.physics_time_s + view.play_speed * dt_s, run->time_s.back());
    }
    view.phase = run->phase[*physics_sample()];
    return;
  }
  if (!view.playing) {
    return;
  }
  const double cycles = view.play_speed * std::fabs(doc.gait().cycles_per_s()) * dt_s;
  // Following the Gait timing panel's table, one cycle lasts its cycle time (times the speed).
  if (!view.dwell_playback || !timing.table()) {
    view.phase = wrap_phase(view.phase + cycles);
    return;
  }
  view.phase = advance_on_timing(*timing.table(), view.phase, view.play_speed * dt_s);
}

void Workbench::frame(double now_s, double dt_s) {
  frame_s_ = now_s;
  // The one point of the frame where the document changes: every panel below draws this state.
  apply_actions();
  recompute();
  advance_playback(dt_s);
  update_poses();
  if (layout_scale != laid_out_scale_) {
    // A new scale (another monitor, View > UI scale): the panels move to the layout of that scale.
    reset_layout_ = reset_layout_ || laid_out_scale_ > 0.0f;
    laid_out_scale_ = layout_scale;
  }

  PanelContext c{*this, view, fields, replay.open, drawn, actions, now_s};
  keyboard_shortcuts(c);
  const float menu_h = main_menu_bar(c);
  layout_panels(c, menu_h);
  if (ui.panels.status_bar) {
    status_bar(c, cover_.background_flags("##status") == 0);
  }
  unsaved_changes_dialog(c);
  help_windows(c);
  message_window(c);
  take_file_choice();
  reset_layout_ = false;
}

// The Trust panel's three tabs: Trust, Gait timing, Optimise (in the tabbed arrangement, three of
// the tabs).
void Workbench::trust_tabs(PanelContext& c) {
  const bool trust_selected = begin_tab("Trust");
  note_item(c, "tab Trust");
  if (trust_selected) {
    trust_panel(c);
    ImGui::EndTabItem();
  }
  const bool bring = std::exchange(view.show_timing_tab, false);
  const bool timing_selected = begin_tab("Gait timing", bring ? ImGuiTabItemFlags_SetSelected : 0);
  note_item(c, "tab Gait timing");
  if (timing_selected) {
    timing_panel(c);
    ImGui::EndTabItem();
  }
  const bool bring_optimize = std::exchange(view.show_optimize_tab, false);
  const bool optimize_selected =
      begin_tab("Optimise", bring_optimize ? ImGuiTabItemFlags_SetSelected : 0);
  note_item(c, "tab Optimise");
  if (optimize_selected) {
    optimize_panel(c);
    ImGui::EndTabItem();
  }
}

// The 3D view, the plot and the Trust panel as tabs of one panel (where three columns do not fit).
void Workbench::tabbed_panel(PanelContext& c, ImVec2 pos, ImVec2 size, ImGuiCond cond) {
  // One panel, no title bar of its own: its tabs are the panels' titles, whole (scrolled, not
  // cut, where they do not fit); the View menu shows and hides them.
  ImGui::SetNextWindowPos(pos, cond);
  ImGui::SetNextWindowSize(size, cond);
  if (ImGui::Begin("##tabs", nullptr,
                   ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar |
                       cover_.background_flags("##tabs") | cover_.return_flags("##tabs")) &&
      ImGui::BeginTabBar("##panels", ImGuiTabBarFlags_FittingPolicyScroll)) {
    auto tab = [&](const char* name, bool shown, auto&& draw) {
      if (!shown) {
        return;
      }
      const bool selected = begin_tab(name);
      note_item(c, std::string("tab ") + name);
      if (selected) {
        draw();
        ImGui::EndTabItem();
      }
    };
    tab("Deviation", ui.panels.deviation, [&] { deviation_panel(c); });
    tab("3D view", ui.panels.view3d, [&] { snake_view_panel(c); });
    if (ui.panels.trust) {
      trust_tabs(c);
    }
    ImGui::EndTabBar();
  }
  ImGui::End();
}

void Workbench::layout_panels(PanelContext& c, float top) {
  const float s = layout_scale;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float font = ImGui::GetFontSize();
  const float right_w = kRightWidth * s;
  // Three columns where they fit: Gait | 3D view over Deviation | Trust. Else the Gait panel (at
  // most half the window: its sliders narrow) and, beside it, one panel whose tabs are the
  // others, each with the whole room.
  const bool tabbed = (kLeftWidth + kRightWidth) * s + kCentreMinEm * font > display.x;
  const float left_w = tabbed ? std::min(kLeftWidth * s, 0.5f * display.x) : kLeftWidth * s;
  if (laid_out_tabbed_ && *laid_out_tabbed_ != tabbed) {
    reset_layout_ = true;  // the other arrangement's panels move to their places
  }
  laid_out_tabbed_ = tabbed;
  const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoCollapse;
  const ImGuiCond cond = reset_layout_ ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
  const float body_h = display.y - top - (ui.panels.status_bar ? status_bar_height(*this) : 0.0f);
  const float centre_w = std::max(0.0f, display.x - left_w - right_w);

  const std::string title =
      std::string("Gait") + (doc.dirty() ? " (unsaved changes)" : "") + "###gait";
  // The frame is cleared to the panels' colour: backgrounds only where panels overlap, and no
  // drawing of a panel the replay panel covers (measured: docs/performance.md).
  cover_.plan({title, "3D view", "Deviation", "Trust", "##tabs", "Replay", "##status"});
  // A panel's close button is a ShowPanel action, as its View menu item is.
  auto panel = [&](const std::string& name, bool shown, Panel id, ImVec2 pos, ImVec2 size,
                   auto&& draw) {
    // A reset moves every panel, the covered ones too: skipped, they would keep the old place and
    // size and come back from under the replay panel there.
    if (!shown || (cover_.hidden(name) && !reset_layout_)) {
      return;
    }
    ImGui::SetNextWindowPos(pos, cond);
    ImGui::SetNextWindowSize(size, cond);
    bool open = true;
    if (ImGui::Begin(name.c_str(), &open,
                     fixed | cover_.background_flags(name) | cover_.return_flags(name))) {
      draw();
    }
    ImGui::End();
    if (!open) {
      actions.push(action::ShowPanel{id, false});
    }
  };

  panel(title, ui.panels.gait, Panel::gait, ImVec2(0, top), ImVec2(left_w, body_h), [&] {
    file_panel(c);
    ImGui::Separator();
    gait_editor_panel(c);
  });
  if (!tabbed) {
    panel("3D view", ui.panels.view3d, Panel::view3d, ImVec2(left_w, top),
          ImVec2(centre_w, body_h * 0.52f), [&] { snake_view_panel(c); });
    panel("Deviation", ui.panels.deviation, Panel::deviation, ImVec2(left_w, top + body_h * 0.52f),
          ImVec2(centre_w, body_h * 0.48f), [&] { deviation_panel(c); });
    panel("Trust", ui.panels.trust, Panel::trust, ImVec2(left_w + centre_w, top),
          ImVec2(right_w, body_h), [&] {
            if (ImGui::BeginTabBar("##right")) {
              trust_tabs(c);
              ImGui::EndTabBar();
            }
          });
  } else if ((ui.panels.view3d || ui.panels.deviation || ui.panels.trust) &&
             (!cover_.hidden("##tabs") || reset_layout_)) {
    tabbed_panel(c, ImVec2(left_w, top), ImVec2(display.x - left_w, body_h), cond);
  }

  // The replay panel covers the 3D view, the plot and the Trust panel; the gait stays in reach
  // where the replay panel has room beside it.
  // A reset while it is closed applies when it opens again (else it came back at its old place
  // and size: the old scale's).
  replay_place_stale_ = replay_place_stale_ || (reset_layout_ && !replay.open);
  if (replay.open) {
    const float replay_x = display.x - left_w >= kReplayMinEm * font ? left_w : 0.0f;
    const ImGuiCond replay_cond = replay_place_stale_ ? ImGuiCond_Always : cond;
    replay_place_stale_ = false;
    ImGui::SetNextWindowPos(ImVec2(replay_x, top), replay_cond);
    ImGui::SetNextWindowSize(ImVec2(display.x - replay_x, body_h), replay_cond);
    ImGui::SetNextWindowBgAlpha(1.0f);  // where it has one: the panels under it must not show
    // In front when it opens, when a new input loads and when the layout is reset (a new UI
    // scale too): the panels it covers were left behind it, but a reset once put them on top.
    if (reset_layout_ || !replay_was_open_ || replay.files.input != replay_raised_for_) {
      ImGui::SetNextWindowFocus();
      replay_raised_for_ = replay.files.input;
    }
    if (ImGui::Begin("Replay", &replay.open, fixed | cover_.background_flags("Replay"))) {
      // The panel's own Load and Export report here: errors (the readers' "file: line N: ...")
      // also go to the dismissable message, its own "replay: ..." notes only to the status bar.
      std::string said;
      replay.draw(table, doc.revision(), doc.gait().temporal_freq_rad_s, said);
      for (const auto& [name, rect] : replay.items()) {
        drawn.items[name] = rect;
      }
      if (!said.empty()) {
        if (said.rfind("replay: ", 0) == 0) {
          status = said;
        } else {
          report_error(said);
        }
      }
    }
    ImGui::End();
  }
  replay_was_open_ = replay.open;
}

}  // namespace gaittrust::gui
