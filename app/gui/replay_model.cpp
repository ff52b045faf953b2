#include "gui/replay_model.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <gaittrust/error.hpp>
#include <gaittrust/io/g2o_file.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/render/colormap.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <mutex>

namespace gaittrust::gui {

namespace {

// Each side is drawn in the ground truth's frame, moved by its own ATE alignment.
Trajectory aligned(const ReplaySide& side) {
  Trajectory t = side.poses;
  if (!side.ate) {
    return t;
  }
  const Similarity& s = side.ate->alignment;
  const Eigen::Quaterniond r(s.rotation);
  for (auto& p : t.poses) {
    p.position = s.apply(p.position);
    p.orientation = (r * p.orientation).normalized();
  }
  return t;
}

ReplayModel::RunMap run_map(io::ColoredPoints points, std::optional<double> rms_m) {
  ReplayModel::RunMap m;
  m.points = std::move(points.positions);
  for (const auto& c : points.colors) {
    m.colors.push_back(IM_COL32(c[0], c[1], c[2], 255));
  }
  m.rms_m = rms_m;
  return m;
}

const ImU32 kUnknown = IM_COL32(110, 110, 110, 255);

}  // namespace

// One background run: copies of its inputs, its progress and results behind a mutex.
struct ReplayModel::OptimizationJob {
  std::optional<PoseGraph> unfiltered;  // empty: the previous gating's result is reused
  std::optional<OptimizedReplaySide> reused_unfiltered;
  PoseGraph filtered;
  VertexStamps stamps;
  std::optional<Trajectory> groundtruth;
  std::string source;

  mutable std::mutex mutex;
  ReplayOptimizationProgress progress;
  std::optional<OptimizedReplaySide> unfiltered_result, filtered_result;
  bool stopped = false;  // a newer gating stopped it: its results are not taken in
  std::atomic<bool> done{false};

  void run(const std::stop_token& stop) {
    auto side = [&](const char* name, PoseGraph graph,
                    const std::string& source_name) -> std::optional<OptimizedReplaySide> {
      GraphOptimizerOptions o;
      o.source = source_name;
      o.on_iteration = [&, name](const GraphOptimizerProgress& p) {
        const std::lock_guard lock(mutex);
        progress.side = name;
        progress.iteration = p.iteration;
        progress.objective = p.objective;
        return !stop.stop_requested();
      };
      {
        const std::lock_guard lock(mutex);
        progress.side = name;
        progress.iteration = 0;
      }
      OptimizedReplaySide r =
          optimize_replay_side(std::move(graph), stamps, groundtruth ? &*groundtruth : nullptr, o);
      if (r.result.stopped) {
        return std::nullopt;
      }
      return r;
    };
    std::optional<OptimizedReplaySide> u = std::move(reused_unfiltered), f;
    try {
      if (unfiltered && !stop.stop_requested()) {
        u = side("unfiltered", std::move(*unfiltered), source);
      }
      if (u && !stop.stop_requested()) {
        f = side("filtered", std::move(filtered), source + " (gated)");
      }
    } catch (const std::exception& e) {
      const std::lock_guard lock(mutex);
      progress.error = e.what();
    }
    const std::lock_guard lock(mutex);
    stopped = stop.stop_requested() || !u || !f;
    unfiltered_result = std::move(u);
    filtered_result = std::move(f);
    progress.running = false;
    done = true;
  }
};

ReplayModel::ReplayModel() = default;

ReplayModel::~ReplayModel() {
  // Ask every run to stop first, then wait: each ends within one solver step.
  thread_.request_stop();
  for (auto& [job, t] : retiring_) {
    t.request_stop();
  }
}

std::size_t visible_until(const Trajectory& t, double time_s) {
  return static_cast<std::size_t>(
      std::upper_bound(t.poses.begin(), t.poses.end(), time_s,
                       [](double v, const StampedPose& p) { return v < p.timestamp_s; }) -
      t.poses.begin());
}

std::vector<std::string> ReplayModel::load(const ReplayFiles& files, ReplayColoring coloring,
                                           const TrustTable& workbench_table, double omega) {
  if (files.input.empty()) {
    throw InputError("replay", "", "expected a trajectory or graph file");
  }
  if (!files.use_workbench_trust && files.trust_file.empty()) {
    throw InputError("replay", "", "expected a trust table file");
  }
  // Everything is read before anything is replaced: a bad file leaves the loaded replay as it was.
  ReplayFiles loaded = files;
  ReplayPaths paths;
  paths.input = files.input;
  paths.stamps = files.stamps;
  paths.phase_source = files.use_phase_log ? ReplayPhaseSource::phase_log : ReplayPhaseSource::gait;
  paths.phase_log = files.phase_log;
  paths.t0_s = files.t0_s;  // with the workbench gait's rate
  paths.trust = files.use_workbench_trust ? "" : files.trust_file;
  paths.groundtruth = files.groundtruth;
  // A file, or a folder written by `gaittrust simulate` (its two odometry runs, phase log and
  // ground truth): the loader tells them apart, as for the command line.
  OpenedReplay opened = open_replay(paths);
  ReplayInputs in = std::move(opened.inputs);
  std::optional<std::pair<Trajectory, Trajectory>> simulation;
  RunMap maps[2];
  if (opened.simulation) {
    SimulationReplayInputs& sim = *opened.simulation;
    const SimulationFolder folder{files.input};
    simulation.emplace(std::move(sim.unfiltered), std::move(sim.filtered));
    maps[0] = run_map(std::move(sim.unfiltered_map), sim.report.unfiltered.map_rms_m);
    maps[1] = run_map(std::move(sim.filtered_map), sim.report.filtered.map_rms_m);
    loaded.phase_log = folder.phase_log().string();
    loaded.groundtruth = folder.groundtruth().string();
    loaded.use_phase_log = true;
  }
  files_ = std::move(loaded);
  inputs_ = std::move(in);
  simulation_ = std::move(simulation);
  map_unfiltered_ = std::move(maps[0]);
  map_filtered_ = std::move(maps[1]);
  coloring_ = coloring;
  source_changed_ = true;
  phases_rate_.reset();
  phases_.clear();
  gate(workbench_table, omega);
  gated_revision_ = -1;  // gate again with the live table at the next update
  return inputs_.warnings;
}

std::string ReplayModel::default_export_name() const {
  return inputs_.source.graph && !simulation_ ? "filtered.g2o" : "filtered.tum";
}

std::function<std::optional<double>(double)> ReplayModel::phase_source(double omega) {
  // The phases of the last gating hold while the source and its phase source stay: a phase log
  // does not move until the next load, the gait's phase moves with its rate.
  phases_reused_ = !source_changed_ && phases_rate_ && !phases_.empty() &&
                   (inputs_.phase_log || *phases_rate_ == omega);
  if (phases_reused_) {
    return phases_.lookup(inputs_.phase_at(omega));
  }
  phases_.clear();
  phases_rate_.reset();
  return inputs_.phase_at(omega);
}

void ReplayModel::gate(const TrustTable& workbench_table, double omega) {
  ++gatings_;
  const auto phase_at = phase_source(omega);
  const TrustTable& table = inputs_.trust ? *inputs_.trust : workbench_table;
  // Only the trust or the phase changed since the last gating: the unfiltered side is reused.
  const bool reuse = replay_ && !source_changed_;
  const Trajectory* gt = inputs_.groundtruth ? &*inputs_.groundtruth : nullptr;
  if (simulation_) {
    replay_ = compare_runs(simulation_->first, simulation_->second, phase_at, table, gt);
  } else {
    replay_ = run_replay(inputs_.source, phase_at, table, gt, 0.02, reuse ? &*replay_ : nullptr);
  }
  source_changed_ = false;
  if (!phases_reused_) {
    std::vector<double> times_s;
    times_s.reserve(replay_->unfiltered.poses.poses.size());
    for (const auto& p : replay_->unfiltered.poses.poses) {
      times_s.push_back(p.timestamp_s);
    }
    phases_.remember(times_s, phase_at);
    phases_rate_ = omega;
  }
  gated_rate_ = omega;
  gated_table_ = table;
  gt_edges_.clear();
  if (gt) {
    for (std::size_t i = 0; i + 1 < gt->poses.size(); ++i) {
      gt_edges_.emplace_back(i, i + 1);
    }
  }
  start_optimization(reuse);
  reshow(!reuse);
}

const ReplaySide& ReplayModel::drawn_unfiltered() const {
  return showing_optimized() ? replay_->unfiltered_optimized->side : replay_->unfiltered;
}

const ReplaySide& ReplayModel::drawn_filtered() const {
  return showing_optimized() ? replay_->filtered_optimized->side : replay_->filtered;
}

void ReplayModel::reshow(bool unfiltered_too) {
  const Trajectory* gt = inputs_.groundtruth ? &*inputs_.groundtruth : nullptr;
  // A simulation's runs are already in the world frame (each starts at its true pose): drawn as
  // they are, with their maps; other inputs are moved onto the ground truth by their ATE alignment.
  if (simulation_) {
    shown_unfiltered_ = replay_->unfiltered.poses;
    shown_filtered_ = replay_->filtered.poses;
  } else {
    if (unfiltered_too) {
      shown_unfiltered_ = aligned(drawn_unfiltered());
    }
    shown_filtered_ = aligned(drawn_filtered());
  }
  if (!unfiltered_too) {
    // The bounds and the axis length follow the unfiltered side, the ground truth and the maps
    // alone, none of which a re-gate changes.
    recolor(!phases_reused_ || coloring_ != ReplayColoring::phase);
    return;
  }
  // What the view frames: the runs, with or without the ground truth and each map (shown or
  // hidden in the panel; a 15 cm run in a 5 m map must not be framed as a dot).
  boxes_ = {};
  for (const auto& p : shown_unfiltered_.poses) {
    boxes_.runs.add(p.position);
  }
  if (gt) {
    for (const auto& p : gt->poses) {
      boxes_.groundtruth.add(p.position);
    }
  }
  for (const auto& p : map_unfiltered_.points) {
    boxes_.map_unfiltered.add(p);
  }
  for (const auto& p : map_filtered_.points) {
    boxes_.map_filtered.add(p);
  }
  // Axes about the size of a typical step, but visible at the fitted zoom (of the runs: the
  // maps may be hidden).
  std::vector<double> steps;
  const auto& p = shown_unfiltered_.poses;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    steps.push_back((p[i + 1].position - p[i].position).norm());
  }
  const double extent_m = bounds({.groundtruth = true}).extent_m;
  double step = extent_m / 100.0;
  if (!steps.empty()) {
    std::nth_element(steps.begin(), steps.begin() + static_cast<long>(steps.size() / 2),
                     steps.end());
    step = steps[steps.size() / 2];
  }
  axis_length_m_ = std::clamp(1.5 * step, extent_m / 200.0, extent_m / 25.0);
  recolor();
}

void ReplayModel::Box::add(const Eigen::Vector3d& p) {
  lo = lo.cwiseMin(p);
  hi = hi.cwiseMax(p);
}

render::SceneBounds ReplayModel::bounds(ReplayFramed what) const {
  Box box = boxes_.runs;
  for (const auto& [on, part] : {std::pair{what.groundtruth, &boxes_.groundtruth},
                                 std::pair{what.map_unfiltered, &boxes_.map_unfiltered},
                                 std::pair{what.map_filtered, &boxes_.map_filtered}}) {
    if (on && part->lo.x() <= part->hi.x()) {
      box.add(part->lo);
      box.add(part->hi);
    }
  }
  render::SceneBounds b;  // as render::bounds_of: the centre, the largest side (1 mm at least)
  if (box.lo.x() <= box.hi.x()) {
    b.centre = 0.5 * (box.lo + box.hi);
    b.extent_m = std::max(1e-3, (box.hi - box.lo).maxCoeff());
  }
  return b;
}

bool ReplayModel::optimizable() const {
  return replay_ && replay_->graph_input && !simulation_ && inputs_.source.graph;
}

void ReplayModel::stop_optimization() {
  if (job_) {
    thread_.request_stop();
    if (!job_->done) {
      ++superseded_;
    }
    retiring_.emplace_back(std::move(job_), std::move(thread_));
    job_.reset();
  }
}

void ReplayModel::start_optimization(bool same_source) {
  // The unfiltered side does not depend on the trust: a finished result is kept across re-gates.
  std::optional<OptimizedReplaySide> previous_unfiltered;
  if (job_ && job_->done) {
    const std::lock_guard lock(job_->mutex);
    previous_unfiltered = job_->unfiltered_result;
  }
  stop_optimization();
  if (!optimizable()) {
    return;
  }
  if (!same_source) {
    previous_unfiltered.reset();
  }
  auto job = std::make_shared<OptimizationJob>();
  if (previous_unfiltered) {
    job->reused_unfiltered = std::move(previous_unfiltered);
  } else {
    job->unfiltered = *inputs_.source.graph;
  }
  job->filtered = replay_->filtered_graph;
  job->stamps = inputs_.source.stamps;
  job->groundtruth = inputs_.groundtruth;
  job->source = files_.input;
  job->progress.running = true;
  job_ = job;
  thread_ = std::jthread([job](std::stop_token stop) { job->run(stop); });
  ++started_;
}

bool ReplayModel::poll() {
  // Superseded runs that have finished their last step are joined (at once) and forgotten.
  std::erase_if(retiring_, [](const auto& r) { return r.first->done.load(); });
  if (!job_ || !job_->done || !replay_ || replay_->filtered_optimized) {
    return false;
  }
  {
    const std::lock_guard lock(job_->mutex);
    if (job_->stopped) {
      return false;
    }
    replay_->unfiltered_optimized = job_->unfiltered_result;
    replay_->filtered_optimized = job_->filtered_result;
  }
  if (show_optimized_) {
    reshow(true);
  }
  return true;
}

bool ReplayModel::optimized() const {
  return replay_ && replay_->unfiltered_optimized && replay_->filtered_optimized;
}

bool ReplayModel::showing_optimized() const {
  return show_optimized_ && optimized();
}

ReplayOptimizationProgress ReplayModel::optimization_progress() const {
  if (!job_) {
    return {};
  }
  const std::lock_guard lock(job_->mutex);
  return job_->progress;
}

std::size_t ReplayModel::optimizations_superseded() const {
  return superseded_;
}

void ReplayModel::wait_for_optimization() {
  if (thread_.joinable()) {
    thread_.join();
  }
  for (auto& [job, t] : retiring_) {
    if (t.joinable()) {
      t.join();
    }
  }
  poll();
}

void ReplayModel::set_show_optimized(bool on) {
  if (on == show_optimized_) {
    return;
  }
  const bool was = showing_optimized();
  show_optimized_ = on;
  if (replay_ && was != showing_optimized()) {
    reshow(true);
  }
}

void ReplayModel::export_optimized(const std::string& path, bool filtered) const {
  if (!optimized()) {
    throw InputError("replay", "",
                     optimizable() ? "expected the optimisation to finish before the export"
                                   : "expected a g2o graph (only a graph is optimised)");
  }
  const OptimizedReplaySide& s =
      filtered ? *replay_->filtered_optimized : *replay_->unfiltered_optimized;
  io::write_file_atomically(path, io::format_g2o(s.graph));
}

void ReplayModel::recolor(bool unfiltered_too) {
  if (!replay_) {
    return;
  }
  const Replay& r = *replay_;
  const std::size_t n = r.unfiltered.poses.poses.size();
  double max_error = 0.0;
  const ReplaySide &du = drawn_unfiltered(), &df = drawn_filtered();
  for (const ReplaySide* s : {&du, &df}) {
    if (!s->ate) {
      continue;
    }
    for (double e : s->ate->error_m) {
      if (std::isfinite(e)) {
        max_error = std::max(max_error, e);
      }
    }
  }
  auto color_of = [&](double phase, double g, const ReplaySide& side, std::size_t side_index) {
    switch (coloring_) {
      case ReplayColoring::phase:
        return std::isfinite(phase) ? render::cyclic_color(phase) : kUnknown;
      case ReplayColoring::trust:
        return render::trust_color(g);
      case ReplayColoring::error:
        if (!side.ate || !std::isfinite(side.ate->error_m[side_index]) || max_error <= 0.0) {
          return kUnknown;
        }
        return render::viridis(side.ate->error_m[side_index] / max_error);
    }
    return kUnknown;
  };
  // Coloured by phase, the unfiltered side keeps its colours while its phases stay.
  if (unfiltered_too || colors_unfiltered_.size() != n || unfiltered_colored_by_ != coloring_) {
    colors_unfiltered_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      colors_unfiltered_[i] = color_of(r.phase[i], r.trust[i], du, i);
    }
    unfiltered_colored_by_ = coloring_;
  }
  colors_filtered_.resize(r.filtered_phase.size());
  for (std::size_t i = 0; i < r.filtered_phase.size(); ++i) {
    colors_filtered_[i] = color_of(r.filtered_phase[i], r.filtered_trust[i], df, i);
  }
}

void ReplayModel::update(const TrustTable& workbench_table, long long revision, double omega,
                         ReplayColoring coloring) {
  if (!replay_) {
    return;
  }
  poll();
  // A simulation's runs do not depend on the rule (only their colours do).
  // Just loaded (no revision known yet) with the table it is showing: nothing to gate again, and
  // the optimisation the load started goes on.
  // A new revision re-gates only when its table differs from the one the replay was gated by (an
  // edit of the timing or of the gait's name leaves the table as it was). Just loaded, the table
  // is the one it shows, and the optimisation the load started goes on.
  const bool table_moved =
      !inputs_.trust && revision != gated_revision_ && gated_table_ != workbench_table;
  const bool rate_moved = !inputs_.phase_log && omega != gated_rate_;
  const bool recolor_only = coloring != coloring_;
  coloring_ = coloring;
  if (table_moved || rate_moved) {
    gate(workbench_table, omega);
  } else if (recolor_only) {
    recolor();
  }
  gated_revision_ = revision;
}

void ReplayModel::export_filtered(const std::string& path) const {
  if (!replay_) {
    throw InputError("replay", "", "expected a loaded replay to export");
  }
  if (simulation_) {
    io::write_file_atomically(path, io::format_tum(simulation_->second));
    return;
  }
  io::write_file_atomically(path, replay_->graph_input ? io::format_g2o(replay_->filtered_graph)
                                                       : io::format_tum(replay_->filtered.poses));
}

std::pair<double, double> ReplayModel::time_span_s() const {
  if (!replay_ || replay_->unfiltered.poses.poses.empty()) {
    return {0.0, 0.0};
  }
  const auto& up = replay_->unfiltered.poses.poses;
  return {up.front().timestamp_s, up.back().timestamp_s};
}

ReplayStatistics ReplayModel::statistics() const {
  ReplayStatistics st;
  if (!replay_) {
    return st;
  }
  const Replay& r = *replay_;
  auto row = [&](const char* name, std::string a, std::string b) {
    st.rows.push_back({name, std::move(a), std::move(b)});
  };
  auto num = [](double v, const char* fmt) {
    char buf[48];
    std::snprintf(buf, sizeof buf, fmt, v);
    return std::string(buf);
  };
  auto loops = [](const ReplaySide& s) {
    return static_cast<std::size_t>(std::count(s.loop.begin(), s.loop.end(), true));
  };
  const ReplaySide &u = r.unfiltered, &f = r.filtered;
  row("poses", std::to_string(u.poses.poses.size()), std::to_string(f.poses.poses.size()));
  row("edges (loops)", std::to_string(u.edges.size()) + " (" + std::to_string(loops(u)) + ")",
      std::to_string(f.edges.size()) + " (" + std::to_string(loops(f)) + ")");
  row("path length", num(u.path_length_m, "%.3f m"), num(f.path_length_m, "%.3f m"));
  auto ate = [&](const ReplaySide& s, double AteResult::*field) {
    if (!s.ate) {
      return std::string("-");
    }
    return num(s.ate->summary.*field, "%.4f m") + " [" + std::to_string(s.ate->summary.pairs) + "]";
  };
  row("ATE rmse [pairs]", ate(u, &AteResult::rmse_m), ate(f, &AteResult::rmse_m));
  row("ATE median", ate(u, &AteResult::median_m), ate(f, &AteResult::median_m));
  row("ATE max", ate(u, &AteResult::max_m), ate(f, &AteResult::max_m));
  auto rpe = [&](const ReplaySide& s, bool rot) {
    if (!s.rpe || s.rpe->pairs == 0) {
      return std::string("-");
    }
    return num(rot ? s.rpe->rot_rmse_deg : s.rpe->trans_rmse_m, rot ? "%.3f deg" : "%.4f m") +
           " [" + std::to_string(s.rpe->pairs) + "]";
  };
  row("RPE rmse [pairs]", rpe(u, false), rpe(f, false));
  row("RPE rot rmse", rpe(u, true), rpe(f, true));
  if (optimized()) {
    // Each side's optimisation: g2o's chi2 before and after, the solver's steps, its wall time.
    const OptimizedReplaySide &uo = *r.unfiltered_optimized, &fo = *r.filtered_optimized;
    auto chi2 = [&](const OptimizedReplaySide& o) {
      return o.result.vertices == 0
                 ? std::string("-")
                 : num(o.result.chi2_initial, "%.4g") + " > " + num(o.result.chi2_final, "%.4g");
    };
    auto steps = [&](const OptimizedReplaySide& o) {  // no vertices: nothing was optimised
      return o.result.vertices == 0 ? std::string("-")
                                    : std::to_string(o.result.iterations) +
                                          (o.result.converged ? "" : " (not converged)");
    };
    row("chi2 start > end", chi2(uo), chi2(fo));
    row("iterations", steps(uo), steps(fo));
    row("optimise time", num(uo.result.time_s, "%.3f s"), num(fo.result.time_s, "%.3f s"));
    row("parts", std::to_string(uo.result.parts), std::to_string(fo.result.parts));
    row("opt. ATE rmse", ate(uo.side, &AteResult::rmse_m), ate(fo.side, &AteResult::rmse_m));
    row("opt. RPE rmse", rpe(uo.side, false), rpe(fo.side, false));
  }
  if (simulation_) {
    auto map = [&](const RunMap& m) {
      return m.rms_m ? num(*m.rms_m, "%.4f m") + " [" + std::to_string(m.points.size()) + "]"
                     : std::string("-");
    };
    row("map rms [points]", map(map_unfiltered_), map(map_filtered_));
  }
  st.notes.push_back("dropped " + std::to_string(r.dropped) +
                     " (no phase: " + std::to_string(r.outside_phase_log) + ")");
  if (r.graph_input) {
    st.notes.push_back("edges: " + std::to_string(r.dropped_edges) + " dropped, " +
                       std::to_string(r.bridged_edges) + " bridged, " +
                       std::to_string(r.scaled_edges) + " scaled");
    if (r.unbridged_gaps) {
      st.notes.push_back(std::to_string(r.unbridged_gaps) + " gaps could not be bridged");
    }
  }
  if (optimizable() && !optimized()) {
    const ReplayOptimizationProgress p = optimization_progress();
    if (!p.error.empty()) {
      st.notes.push_back("not optimised: " + p.error);
    } else if (p.running) {
      st.notes.push_back("optimising " + p.side + ": step " + std::to_string(p.iteration) +
                         ", chi2 " + num(p.objective, "%.4g"));
    }
  }
  return st;
}

}  // namespace gaittrust::gui
