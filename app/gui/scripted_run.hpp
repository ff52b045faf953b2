#pragma once
// The workbench's scripted runs, for tests, measurements and figures: --set and --drag (edits
// through the action path, as a slider makes them), --replay (the replay panel opened at start),
// and after --frames frames a --screenshot, an --export-trust or --frame-stats. No window code:
// main_gui.cpp runs the frames and hands over the framebuffer.
#include <functional>
#include <gaittrust/text/atomic_file.hpp>
#include <string>
#include <vector>

#include "gui/workbench.hpp"

namespace CLI {
class App;
}

namespace gaittrust::gui {

struct ScriptOptions {
  std::string screenshot, export_trust, frame_stats, drag;
  std::string export_timing;  // the Gait timing panel's table (format by extension)
  bool show_timing = false;   // the Gait timing tab in front
  long long frames = 3;
  std::vector<std::string> set;
  std::string recorded_curve;      // a curve CSV drawn over the deviation plot
  std::string robot, joint_log;    // File > Open robot... and File > Open joint log...
  double play_physics_at_s = 0.0;  // Play physics on, the run's time shown
  bool play_physics_set = false;
  // The replay panel, opened at start.
  std::string replay, replay_stamps, replay_phase_log, replay_groundtruth, replay_trust;
  std::string replay_layout = "overlay", replay_color = "phase", replay_view = "top";
  double replay_t0 = 0.0, replay_timeline = 1.0;
  bool replay_t0_set = false, replay_no_axes = false, replay_unoptimized = false;
  // The Optimise panel's search, run at start (with --optimize-vary) and waited for before the
  // last frame.
  std::vector<std::string> optimize_vary, optimize_constraints;
  std::string optimize_objectives = "trusted-share,blur";
  long long optimize_population = 40, optimize_generations = 49, optimize_seed = 1;

  // The files the run writes, by option, for io::check_output_paths.
  std::vector<io::NamedOutput> outputs() const {
    return {{"--screenshot", screenshot},
            {"--export-trust", export_trust},
            {"--frame-stats", frame_stats},
            {"--export-timing", export_timing}};
  }

  // Whether the run ends by itself after --frames frames (no session is read or written then).
  bool scripted() const {
    return !screenshot.empty() || !export_trust.empty() || !frame_stats.empty() ||
           !export_timing.empty();
  }
};

// The options above, on the program's command line.
void add_script_options(CLI::App& app, ScriptOptions& opt);

// What one frame cost, as main_gui.cpp measures it: the whole frame (input to glFinish), its parts
// (ImGui and the workbench; ImGui_ImplOpenGL3_RenderDrawData; glFinish, the rasteriser threads),
// the process's CPU time over the frame (every thread, llvmpipe's included: on a loaded machine
// a better guide than the wall time), its minor page faults (getrusage) and what ImGui drew.
struct FrameSample {
  double frame_ms = 0.0, cpu_ms = 0.0, render_ms = 0.0, finish_ms = 0.0, process_cpu_ms = 0.0;
  long minor_faults = 0, covered_px = 0;
  int draw_cmds = 0, vertices = 0, indices = 0;
};

class ScriptedRun {
 public:
  // Applies --set, checks --drag (both through the workbench's action path, so a bad key or value
  // is the InputError the slider would give, naming the option) and opens --replay.
  ScriptedRun(const ScriptOptions& opt, Workbench& wb);

  bool scripted() const { return opt_.scripted(); }
  // Queues this frame's --drag value (a slider drag from FROM to TO and back).
  void before_frame(double now_s);
  // Counts the frame and what it cost. At --frames frames of a scripted run: writes the
  // screenshot (through write_png, the window's framebuffer), exports the trust table, and
  // returns true (the run is done).
  bool after_frame(const FrameSample& sample,
                   const std::function<void(const std::string&)>& write_png);
  // Writes --frame-stats: median and 95th percentile of the frame, medians of its parts and
  // counts (first frames skipped).
  void write_frame_stats(int width, int height) const;

 private:
  void open_replay();
  void start_optimize();

  const ScriptOptions& opt_;
  Workbench& wb_;
  std::string drag_key_;
  double drag_from_ = 0.0, drag_to_ = 0.0;
  bool drag_integer_ = false;
  long long frame_ = 0;
  std::vector<FrameSample> samples_;
};

}  // namespace gaittrust::gui
