#pragma once
// The replay panel's model: the files it opened (a trajectory, a pose graph or a `gaittrust
// simulate` folder, read by core's replay loader with the command line's rules), the replay gated
// by the workbench's live trust table (or a trust file), what the view draws (each side aligned
// onto the ground truth, colours by phase, trust or error, the maps of a simulation), the
// statistics it lists, and the export of the filtered result. A graph's two sides are optimised
// in the background on every load and re-gate (a newer gating stops and supersedes an older
// run); the view shows them before or after optimisation. No ImGui calls: the view
// (replay_panel.hpp) draws it, and the tests drive it headless.
#include <functional>
#include <gaittrust/io/replay_inputs.hpp>
#include <gaittrust/render/pose_graph_view.hpp>
#include <gaittrust/slam/replay.hpp>
#include <gaittrust/trust/trust.hpp>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "gui/phase_memo.hpp"

namespace gaittrust::gui {

struct ReplayFiles {
  std::string input;      // TUM trajectory, g2o graph or simulation folder
  std::string stamps;     // graph vertex times (optional)
  std::string phase_log;  // used when use_phase_log
  double t0_s = 0.0;      // else phase(t) = frac((t - t0) omega / 2 pi), omega of the gait
  bool use_phase_log = true;
  std::string groundtruth;  // optional
  std::string trust_file;   // used when !use_workbench_trust
  bool use_workbench_trust = true;
};

enum class ReplayColoring { phase, trust, error };

// What the view frames besides the runs: the layers the panel shows.
struct ReplayFramed {
  bool groundtruth = false, map_unfiltered = false, map_filtered = false;
  static ReplayFramed everything() { return {true, true, true}; }
};

// What the statistics table lists: one row a measure, unfiltered and filtered side by side, and
// notes below it. Every error is shown with the number of pairs it was computed from.
struct ReplayStatistics {
  struct Row {
    std::string name, unfiltered, filtered;
  };
  std::vector<Row> rows;
  std::vector<std::string> notes;
};

// Where the background optimisation is: running (which side, the solver's step and chi2), or
// the error that stopped it (the optimiser refused a graph).
struct ReplayOptimizationProgress {
  bool running = false;
  std::string side;  // "unfiltered" or "filtered" while running
  int iteration = 0;
  double objective = 0.0;
  std::string error;
};

// Poses of `t` (in time order) up to and including time_s.
std::size_t visible_until(const Trajectory& t, double time_s);

class ReplayModel {
 public:
  ReplayModel();
  ~ReplayModel();  // stops the optimisations still running and waits for them
  ReplayModel(const ReplayModel&) = delete;
  ReplayModel& operator=(const ReplayModel&) = delete;

  // Reads the files (InputError naming the file; a failure leaves the loaded replay as it was)
  // and gates them. Returns the readers' warnings, for the caller to show.
  std::vector<std::string> load(const ReplayFiles& files, ReplayColoring coloring,
                                const TrustTable& workbench_table, double temporal_freq_rad_s);
  // Gates again when the workbench's table (a new revision whose table differs from the one last
  // used) or the gait rate moved since the last gating and they are what the replay uses;
  // recolours when the colouring changed. Nothing else is recomputed a frame.
  void update(const TrustTable& workbench_table, long long revision, double temporal_freq_rad_s,
              ReplayColoring coloring);
  // Writes the filtered trajectory (TUM) or graph (g2o) atomically.
  void export_filtered(const std::string& path) const;

  // Optimisation (a graph only; a trajectory or a simulation has no graph to optimise). poll()
  // takes a finished run's result in (update() calls it); returns true when one came in.
  bool poll();
  bool optimizable() const;  // a graph is loaded
  bool optimized() const;    // both sides' results are in for the current gating
  ReplayOptimizationProgress optimization_progress() const;
  // Blocks until the current run ends, then polls (tests and scripted runs).
  void wait_for_optimization();
  // Draw (and colour by error) the optimised vertices when they are in, else the vertices as
  // read and gated.
  void set_show_optimized(bool on);
  bool show_optimized() const { return show_optimized_; }
  bool showing_optimized() const;  // show_optimized() and optimized()
  // Writes one side's optimised graph (g2o) atomically; InputError before the result is in.
  void export_optimized(const std::string& path, bool filtered) const;
  // Runs started, and runs that a newer gating stopped before they finished (for tests).
  std::size_t optimizations_started() const { return started_; }
  std::size_t optimizations_superseded() const;
  // Gatings done since construction (load and re-gates; for tests of what a frame recomputes).
  std::size_t gatings() const { return gatings_; }

  bool loaded() const { return replay_.has_value(); }
  const Replay& replay() const { return *replay_; }
  // The files as loaded: a simulation folder's own phase log and ground truth filled in.
  const ReplayFiles& files() const { return files_; }
  bool is_simulation() const { return simulation_.has_value(); }
  bool gated_by_file() const { return inputs_.trust.has_value(); }
  // A file name for the export, by the input's kind.
  std::string default_export_name() const;

  // What the view draws.
  const Trajectory& shown_unfiltered() const { return shown_unfiltered_; }
  const Trajectory& shown_filtered() const { return shown_filtered_; }
  const std::optional<Trajectory>& groundtruth() const { return inputs_.groundtruth; }
  const std::vector<std::pair<std::size_t, std::size_t>>& groundtruth_edges() const {
    return gt_edges_;
  }
  const std::vector<ImU32>& colors_unfiltered() const { return colors_unfiltered_; }
  const std::vector<ImU32>& colors_filtered() const { return colors_filtered_; }
  struct RunMap {
    std::vector<Eigen::Vector3d> points;
    std::vector<ImU32> colors;
    std::optional<double> rms_m;  // from the simulation's report
  };
  const RunMap& map_unfiltered() const { return map_unfiltered_; }
  const RunMap& map_filtered() const { return map_filtered_; }
  // The box the view frames at zoom 1: the unfiltered run as drawn (the filtered one is a part
  // of it, and a re-gate must not move the view), and what else is shown.
  render::SceneBounds bounds(ReplayFramed what = ReplayFramed::everything()) const;
  double axis_length_m() const { return axis_length_m_; }
  // The unfiltered poses' time span (0, 0 when empty).
  std::pair<double, double> time_span_s() const;

  ReplayStatistics statistics() const;

 private:
  struct OptimizationJob;
  void gate(const TrustTable& workbench_table, double temporal_freq_rad_s);
  void reshow(bool unfiltered_too);
  void recolor(bool unfiltered_too = true);
  std::function<std::optional<double>(double)> phase_source(double temporal_freq_rad_s);
  void start_optimization(bool same_source);
  void stop_optimization();
  const ReplaySide& drawn_unfiltered() const;
  const ReplaySide& drawn_filtered() const;

  ReplayFiles files_;
  ReplayInputs inputs_;  // a simulation's phase log and ground truth too
  // A simulation folder: its unfiltered and filtered odometry runs, compared as they are.
  std::optional<std::pair<Trajectory, Trajectory>> simulation_;
  RunMap map_unfiltered_, map_filtered_;
  bool source_changed_ = true;
  std::optional<Replay> replay_;
  // What is drawn: each side aligned onto the ground truth when there is one.
  Trajectory shown_unfiltered_, shown_filtered_;
  std::vector<std::pair<std::size_t, std::size_t>> gt_edges_;
  std::vector<ImU32> colors_unfiltered_, colors_filtered_;
  struct Box {  // axis-aligned, empty while lo > hi
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
    void add(const Eigen::Vector3d& p);
  };
  struct {
    Box runs, groundtruth, map_unfiltered, map_filtered;  // runs: the unfiltered one
  } boxes_;
  double axis_length_m_ = 0.05;
  long long gated_revision_ = -1;
  double gated_rate_ = 0.0;
  std::optional<TrustTable> gated_table_;  // the table of the last gating
  std::size_t gatings_ = 0;
  // phase_at of each unfiltered pose's time, kept while the source and the phase source stay
  // (a re-gate for a new table asks for the same times again).
  PhaseMemo phases_;
  std::optional<double> phases_rate_;  // the rate they were computed at; empty: none kept
  bool phases_reused_ = false;         // the last gating took its phases from phases_
  ReplayColoring coloring_ = ReplayColoring::phase;
  ReplayColoring unfiltered_colored_by_ = ReplayColoring::phase;  // colors_unfiltered_'s colouring
  // The current run and the superseded ones still finishing their step (reaped by poll()). The
  // job owns copies of its inputs, so a run never reads what the model replaces.
  std::shared_ptr<OptimizationJob> job_;
  std::jthread thread_;
  std::vector<std::pair<std::shared_ptr<OptimizationJob>, std::jthread>> retiring_;
  std::size_t started_ = 0, superseded_ = 0;
  bool show_optimized_ = true;  // the result, once it is in
};

}  // namespace gaittrust::gui
