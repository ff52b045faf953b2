#include "gui/scripted_run.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <gaittrust/error.hpp>
#include <gaittrust/model/parameter_registry.hpp>
#include <gaittrust/text/atomic_file.hpp>

#include "cli/common.hpp"

namespace gaittrust::gui {

namespace {

// A whole finite number ("0.4", "-1e-3"); else InputError naming the option and what it got.
double parse_number(const std::string& text, const std::string& option, const std::string& what) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) {
    throw InputError(option, "", "expected a number as " + what + ", got '" + text + "'");
  }
  return v;
}

constexpr const char* kTimelineKey = "replay.timeline";

}  // namespace

void add_script_options(CLI::App& app, ScriptOptions& opt) {
  app.add_option("--screenshot", opt.screenshot,
                 "Render --frames frames, write the window as PNG, exit");
  app.add_option("--frames", opt.frames, "Frames to render before the screenshot (default 3)");
  app.add_option("--set", opt.set,
                 "KEY=VALUE: set a gait, rule or timing value as a slider would; repeatable");
  app.add_option("--export-trust", opt.export_trust,
                 "After --frames frames, export the trust table (format by extension)");
  app.add_option("--export-timing", opt.export_timing,
                 "After --frames frames, export the Gait timing panel's table (format by "
                 "extension: .json, .csv, .hpp)");
  app.add_flag("--show-timing", opt.show_timing, "Start with the Gait timing tab in front");
  app.add_option("--frame-stats", opt.frame_stats,
                 "After --frames frames, write frame-time statistics (JSON)");
  app.add_option("--drag", opt.drag,
                 "KEY=FROM:TO: move a value every frame, as a slider drag would "
                 "(replay.timeline: the replay panel's timeline)");
  app.add_option("--recorded-curve", opt.recorded_curve,
                 "A curve CSV (gaittrust curve --recording) drawn over the deviation plot");
  app.add_option("--robot", opt.robot,
                 "A URDF robot the gait is evaluated on (File > Open robot...)");
  app.add_option("--joint-log", opt.joint_log,
                 "A joint-log CSV: its measured curve over the plot and the gait fit's readout "
                 "(File > Open joint log...)");
  app.add_option("--play-physics", opt.play_physics_at_s,
                 "S: the 3D view shows the simulated body S seconds into the Locomotion "
                 "readout's run (Play physics)")
      ->each([&opt](const std::string&) { opt.play_physics_set = true; });
  app.add_option("--replay", opt.replay, "Open the replay panel on this trajectory or g2o graph");
  app.add_option("--replay-stamps", opt.replay_stamps, "Vertex times of the graph");
  app.add_option("--replay-phase-log", opt.replay_phase_log, "Phase log of the replay");
  app.add_option("--replay-t0", opt.replay_t0, "Time of phase 0 (phase from the gait's rate)")
      ->each([&opt](const std::string&) { opt.replay_t0_set = true; });
  app.add_option("--replay-groundtruth", opt.replay_groundtruth, "Ground truth of the replay");
  app.add_option("--replay-trust", opt.replay_trust,
                 "Trust table file (default: the workbench's live rule)");
  app.add_option("--replay-layout", opt.replay_layout, "overlay (default) or side-by-side");
  app.add_option("--replay-color", opt.replay_color, "phase (default), trust or error");
  app.add_option("--replay-view", opt.replay_view, "top (default), front or 3d");
  app.add_flag("--replay-no-axes", opt.replay_no_axes, "Draw the poses without their axes");
  app.add_flag("--replay-unoptimized", opt.replay_unoptimized,
               "Draw a graph's vertices before optimisation (default: after, once optimised)");
  app.add_option("--replay-timeline", opt.replay_timeline,
                 "Fraction of the time span shown (0..1)");
  app.add_option("--optimize-vary", opt.optimize_vary,
                 "KEY=LO:HI: run the Optimise panel's search at start over these keys "
                 "(as optimize --vary); repeatable");
  app.add_option("--optimize-objectives", opt.optimize_objectives,
                 "The search's objectives (default trusted-share,blur)");
  app.add_option("--optimize-constraint", opt.optimize_constraints,
                 "NAME>=V or NAME<=V (as optimize --constraint); repeatable");
  app.add_option("--optimize-population", opt.optimize_population,
                 "Gaits per generation (default 40)");
  app.add_option("--optimize-generations", opt.optimize_generations,
                 "Generations after the first (default 49)");
  app.add_option("--optimize-seed", opt.optimize_seed, "The search's seed (default 1)");
}

ScriptedRun::ScriptedRun(const ScriptOptions& opt, Workbench& wb) : opt_(opt), wb_(wb) {
  // Every output path is checked before any frame runs, so a bad one (a missing folder, a
  // folder, two outputs in one file) ends the run before another output has replaced its file.
  io::check_output_paths(opt.outputs());
  if (!opt.screenshot.empty()) {
    cli::check_png_output("--screenshot", opt.screenshot);  // figures' one rule (cli.md)
  }
  // --set goes through the same action as a slider; the first bad one ends the run (exit 2).
  for (const auto& s : opt.set) {
    const auto eq = s.find('=');
    if (eq == std::string::npos) {
      throw InputError("--set", "", "expected KEY=VALUE, got '" + s + "'");
    }
    const double v = parse_number(s.substr(eq + 1), "--set " + s, "VALUE after '='");
    wb.actions.push(action::SetValue{s.substr(0, eq), v, -1e9, "--set"});
  }
  if (!opt.recorded_curve.empty()) {
    wb.actions.push(action::LoadRecordedCurve{opt.recorded_curve});
  }
  if (!opt.robot.empty()) {
    wb.actions.push(action::LoadRobot{opt.robot});
  }
  if (!opt.joint_log.empty()) {
    wb.actions.push(action::LoadJointLog{opt.joint_log});
  }
  wb.apply_actions(Workbench::OnError::rethrow);
  wb.finish_joint_log_now();  // before the first frame: the screenshot shows it

  // --drag KEY=FROM:TO: both ends must be values the slider could set.
  if (!opt.drag.empty()) {
    const auto eq = opt.drag.find('=');
    const auto colon = opt.drag.find(':', eq == std::string::npos ? 0 : eq);
    if (eq == std::string::npos || colon == std::string::npos) {
      throw InputError("--drag", "", "expected KEY=FROM:TO, got '" + opt.drag + "'");
    }
    drag_key_ = opt.drag.substr(0, eq);
    drag_from_ = parse_number(opt.drag.substr(eq + 1, colon - eq - 1), "--drag", "FROM");
    drag_to_ = parse_number(opt.drag.substr(colon + 1), "--drag", "TO");
    if (drag_key_ == kTimelineKey) {
      // The replay panel's timeline slider: a view value, not the document's.
      if (!(drag_from_ >= 0.0 && drag_from_ <= 1.0 && drag_to_ >= 0.0 && drag_to_ <= 1.0)) {
        throw InputError("--drag", "", "expected replay.timeline=FROM:TO within 0..1");
      }
      wb.replay.timeline = drag_from_;
    } else {
      // Stamped at the time of the first frame, so that the drag is one undo step.
      wb.actions.push(action::SetValue{drag_key_, drag_to_, 0.0, "--drag"});
      wb.actions.push(action::SetValue{drag_key_, drag_from_, 0.0, "--drag"});
      wb.apply_actions(Workbench::OnError::rethrow);
    }
    const ParameterDef* def = find_parameter(drag_key_);
    drag_integer_ = def && def->is_integer;
  }

  if (!opt.replay.empty()) {
    open_replay();
  }
  wb.view.show_timing_tab = opt.show_timing;
  if (opt.play_physics_set) {
    cli::check_number_option("--play-physics", opt.play_physics_at_s, 0.0, 1e4);
    wb.view.play_physics = true;
    wb.view.physics_time_s = opt.play_physics_at_s;
  }
  if (!opt.optimize_vary.empty()) {
    start_optimize();
  }
}

// The panel's fields set from the options and Run pressed: a bad key, range, objective or
// constraint is the InputError the command line's option gives (exit 2 before the first frame).
void ScriptedRun::start_optimize() {
  OptimizeSettings& s = wb_.fields.optimize;
  s.vary.clear();
  for (const auto& v : opt_.optimize_vary) {
    const optimize::VaryRange r = optimize::parse_vary_range(v, "--optimize-vary " + v);
    s.vary.push_back({r.key, r.lo, r.hi});
  }
  s.objectives = optimize::parse_objective_list(opt_.optimize_objectives, "--optimize-objectives");
  s.constraints = opt_.optimize_constraints;
  cli::check_int_option("--optimize-population", opt_.optimize_population, 8, 10000);
  cli::check_int_option("--optimize-generations", opt_.optimize_generations, 0, 100000);
  cli::check_int_option("--optimize-seed", opt_.optimize_seed, 0, 4294967295LL);
  s.population = static_cast<int>(opt_.optimize_population);
  s.generations = static_cast<int>(opt_.optimize_generations);
  s.seed = opt_.optimize_seed;
  wb_.actions.push(action::StartOptimize{s});
  wb_.apply_actions(Workbench::OnError::rethrow);
  wb_.view.show_optimize_tab = true;
}

void ScriptedRun::open_replay() {
  ReplayPanel& r = wb_.replay;
  r.open = true;
  r.files.input = opt_.replay;
  r.files.stamps = opt_.replay_stamps;
  r.files.phase_log = opt_.replay_phase_log;
  r.files.use_phase_log = !opt_.replay_t0_set;
  if (!std::filesystem::is_directory(opt_.replay) &&
      opt_.replay_t0_set == !opt_.replay_phase_log.empty()) {
    throw InputError("--replay", "", "expected one of --replay-phase-log F or --replay-t0 S");
  }
  r.files.t0_s = opt_.replay_t0;
  r.files.groundtruth = opt_.replay_groundtruth;
  r.files.trust_file = opt_.replay_trust;
  r.files.use_workbench_trust = opt_.replay_trust.empty();
  if (opt_.replay_layout == "overlay" || opt_.replay_layout == "side-by-side") {
    r.layout = opt_.replay_layout == "overlay" ? ReplayLayout::overlay : ReplayLayout::side_by_side;
  } else {
    throw InputError("--replay-layout", "", "expected overlay or side-by-side");
  }
  const std::vector<std::string> colors{"phase", "trust", "error"};
  const auto c = std::find(colors.begin(), colors.end(), opt_.replay_color);
  if (c == colors.end()) {
    throw InputError("--replay-color", "", "expected phase, trust or error");
  }
  r.coloring = static_cast<ReplayColoring>(c - colors.begin());
  if (opt_.replay_view == "top") {
    r.camera.top();
  } else if (opt_.replay_view == "front") {
    r.camera.front();
  } else if (opt_.replay_view == "3d") {
    r.camera = render::OrbitCamera{};
  } else {
    throw InputError("--replay-view", "", "expected 3d, top or front");
  }
  r.timeline = opt_.replay_timeline;
  r.axes = !opt_.replay_no_axes;
  r.set_show_optimized(!opt_.replay_unoptimized);
  wb_.recompute();
  r.load(wb_.table, wb_.doc.gait().temporal_freq_rad_s);
}

void ScriptedRun::before_frame(double now_s) {
  if (scripted() && wb_.replay.open && frame_ + 1 == opt_.frames) {
    // The last frame of a scripted run draws the replay as optimised, not as it was meanwhile.
    wb_.replay.wait_for_optimization();
  }
  if (!opt_.screenshot.empty() && frame_ + 1 == opt_.frames) {
    // ... and the Locomotion readout of the gait it shows, not the run before it.
    wb_.finish_locomotion_now();
  }
  if (scripted() && frame_ + 1 == opt_.frames) {
    wb_.optimizer.wait();  // ... and the Optimise panel's whole front
  }
  if (drag_key_.empty()) {
    return;
  }
  const double f = 0.5 - 0.5 * std::cos(static_cast<double>(frame_) * 0.05);
  double v = drag_from_ + (drag_to_ - drag_from_) * f;
  if (drag_integer_) {
    v = std::round(v);  // as an integer slider moves
  }
  if (drag_key_ == kTimelineKey) {
    wb_.replay.timeline = v;
    return;
  }
  wb_.actions.push(action::SetValue{drag_key_, v, now_s, "--drag"});
}

bool ScriptedRun::after_frame(const FrameSample& sample,
                              const std::function<void(const std::string&)>& write_png) {
  ++frame_;
  if (!opt_.frame_stats.empty()) {
    samples_.push_back(sample);
  }
  if (!scripted() || frame_ != opt_.frames) {
    return false;
  }
  if (!opt_.screenshot.empty()) {
    write_png(opt_.screenshot);
  }
  if (!opt_.export_trust.empty()) {
    wb_.actions.push(
        action::ExportTrust{opt_.export_trust, io::table_file_format_for_path(opt_.export_trust)});
    wb_.apply_actions(Workbench::OnError::rethrow);
  }
  if (!opt_.export_timing.empty()) {
    wb_.actions.push(action::ExportTiming{opt_.export_timing,
                                          io::table_file_format_for_path(opt_.export_timing)});
    wb_.apply_actions(Workbench::OnError::rethrow);
  }
  return true;
}

namespace {

// The q-quantile (0..1) of one field over the samples.
template <class Field>
double quantile_of(const std::vector<FrameSample>& samples, Field field, double q) {
  std::vector<double> v;
  v.reserve(samples.size());
  for (const FrameSample& s : samples) {
    v.push_back(static_cast<double>(field(s)));
  }
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(static_cast<double>(v.size()) * q))];
}

}  // namespace

void ScriptedRun::write_frame_stats(int width, int height) const {
  if (opt_.frame_stats.empty() || samples_.empty()) {
    return;
  }
  // Skipping the first frames (font upload, first-time setup).
  const std::size_t skip = std::min<std::size_t>(10, samples_.size() / 2);
  const std::vector<FrameSample> s(samples_.begin() + static_cast<long>(skip), samples_.end());
  auto median = [&](auto field) { return quantile_of(s, field, 0.5); };
  char buf[768];
  std::snprintf(
      buf, sizeof buf,
      "{\"frames\": %zu, \"median_ms\": %.3f, \"p95_ms\": %.3f, \"cpu_median_ms\": %.3f, "
      "\"render_median_ms\": %.3f, \"finish_median_ms\": %.3f, \"process_cpu_median_ms\": %.3f, "
      "\"minor_faults_median\": %.0f, \"draw_cmds_median\": %.0f, \"vertices_median\": %.0f, "
      "\"indices_median\": %.0f, \"covered_px_median\": %.0f, \"curve_ms\": %.4f, \"width\": %d, "
      "\"height\": %d}\n",
      s.size(), median([](const FrameSample& f) { return f.frame_ms; }),
      quantile_of(
          s, [](const FrameSample& f) { return f.frame_ms; }, 0.95),
      median([](const FrameSample& f) { return f.cpu_ms; }),
      median([](const FrameSample& f) { return f.render_ms; }),
      median([](const FrameSample& f) { return f.finish_ms; }),
      median([](const FrameSample& f) { return f.process_cpu_ms; }),
      median([](const FrameSample& f) { return f.minor_faults; }),
      median([](const FrameSample& f) { return f.draw_cmds; }),
      median([](const FrameSample& f) { return f.vertices; }),
      median([](const FrameSample& f) { return f.indices; }),
      median([](const FrameSample& f) { return f.covered_px; }), wb_.curve_compute_ms, width,
      height);
  io::write_file_atomically(opt_.frame_stats, buf);
}

}  // namespace gaittrust::gui
