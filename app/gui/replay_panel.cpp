#include "gui/replay_panel.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <gaittrust/error.hpp>
#include <gaittrust/io/atomic_file.hpp>
#include <gaittrust/io/g2o_file.hpp>
#include <gaittrust/io/phase_log_file.hpp>
#include <gaittrust/io/point_cloud_file.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/render/colormap.hpp>
#include <gaittrust/slam/graph_algebra.hpp>
#include <nlohmann/json.hpp>
#include <numbers>

#include "cli/common.hpp"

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

std::size_t visible_until(const Trajectory& t, double time_s) {
  return static_cast<std::size_t>(
      std::upper_bound(t.poses.begin(), t.poses.end(), time_s,
                       [](double v, const StampedPose& p) { return v < p.timestamp_s; }) -
      t.poses.begin());
}

const ImU32 kUnknown = IM_COL32(110, 110, 110, 255);

}  // namespace

void ReplayPanel::load(const TrustTable& workbench_table, double temporal_freq_rad_s) {
  if (files.input.empty()) {
    throw InputError("replay", "", "expected a trajectory or graph file");
  }
  if (std::filesystem::is_directory(files.input)) {
    load_simulation_folder(workbench_table, temporal_freq_rad_s);
    return;
  }
  // Everything is read before anything is replaced: a bad file leaves the loaded replay as it was.
  const std::string text = io::read_text_file(files.input);
  std::optional<Trajectory> trajectory;
  std::optional<PoseGraph> graph;
  io::VertexStamps stamps;
  if (io::looks_like_g2o(text)) {
    graph = io::parse_g2o(text, files.input);
    initial_guess_from_sequential_edges(*graph);
    stamps = cli::load_vertex_stamps(files.stamps, *graph);
  } else {
    trajectory = io::parse_trajectory(text, files.input);
    if (!trajectory->stamped) {
      throw InputError(files.input, "", "expected time stamps (TUM), got KITTI poses");
    }
  }
  std::optional<PhaseLog> log;
  if (files.use_phase_log) {
    if (files.phase_log.empty()) {
      throw InputError("replay", "", "expected a phase log file");
    }
    log = io::read_phase_log(files.phase_log);
  }
  std::optional<Trajectory> gt;
  if (!files.groundtruth.empty()) {
    gt = io::read_trajectory_file(files.groundtruth);
    if (!gt->stamped) {
      throw InputError(files.groundtruth, "", "expected time stamps (TUM), got KITTI poses");
    }
  }
  std::optional<TrustTable> file_trust;
  if (!files.use_workbench_trust) {
    file_trust = io::read_trust_file(files.trust_file);
  }
  simulation_runs_.reset();
  map_unfiltered_ = map_filtered_ = RunMap{};
  source_.trajectory = std::move(trajectory);
  source_.graph = std::move(graph);
  source_.stamps = std::move(stamps);
  source_changed_ = true;
  phase_log_ = std::move(log);
  groundtruth_ = std::move(gt);
  file_trust_ = std::move(file_trust);
  gate(workbench_table, temporal_freq_rad_s);
  if (export_path.empty()) {
    export_path = source_.graph ? "filtered.g2o" : "filtered.tum";
  }
}

void ReplayPanel::load_simulation_folder(const TrustTable& workbench_table, double omega) {
  // A folder written by `gaittrust simulate`: its two odometry runs, phase log and ground truth.
  const std::filesystem::path dir = files.input;
  if (!std::filesystem::exists(dir / "report.json")) {
    throw InputError(files.input, "", "expected a simulation folder (with report.json)");
  }
  auto run = [&](const char* name) {
    const auto path = dir / name;
    return std::filesystem::exists(path) ? io::read_trajectory_file(path.string()) : Trajectory{};
  };
  std::pair<Trajectory, Trajectory> runs{run("unfiltered.tum"), run("filtered.tum")};
  PhaseLog log = io::read_phase_log((dir / "phase.csv").string());
  RunMap maps[2];
  const nlohmann::json report =
      nlohmann::json::parse(io::read_text_file((dir / "report.json").string()), nullptr, false);
  const char* names[2] = {"unfiltered", "filtered"};
  for (int i = 0; i < 2; ++i) {
    const auto ply = dir / (std::string(names[i]) + ".ply");
    if (std::filesystem::exists(ply)) {
      io::ColoredPoints pts = io::read_ply_file(ply.string());
      maps[i].points = std::move(pts.positions);
      for (const auto& c : pts.colors) {
        maps[i].colors.push_back(IM_COL32(c[0], c[1], c[2], 255));
      }
    }
    if (report.is_object() && report.contains(names[i]) && report[names[i]].is_object() &&
        report[names[i]].value("map_rms_m", nlohmann::json()).is_number()) {
      maps[i].rms_m = report[names[i]]["map_rms_m"].get<double>();
    }
  }
  Trajectory gt = io::read_trajectory_file((dir / "groundtruth.tum").string());
  std::optional<TrustTable> file_trust;
  if (!files.use_workbench_trust) {
    file_trust = io::read_trust_file(files.trust_file);
  }
  simulation_runs_ = std::move(runs);
  map_unfiltered_ = std::move(maps[0]);
  map_filtered_ = std::move(maps[1]);
  phase_log_ = std::move(log);
  groundtruth_ = std::move(gt);
  file_trust_ = std::move(file_trust);
  files.phase_log = (dir / "phase.csv").string();
  files.groundtruth = (dir / "groundtruth.tum").string();
  files.use_phase_log = true;
  source_changed_ = true;
  gate(workbench_table, omega);
  if (export_path.empty()) {
    export_path = "filtered.tum";
  }
}

void ReplayPanel::gate(const TrustTable& workbench_table, double omega) {
  std::function<std::optional<double>(double)> phase_at;
  if (phase_log_) {
    phase_at = [this](double t) { return phase_log_->phase_at(t); };
  } else {
    phase_at = gait_phase_source(omega, files.t0_s);
  }
  const TrustTable& table = file_trust_ ? *file_trust_ : workbench_table;
  // Only the trust or the phase changed since the last gating: the unfiltered side is reused.
  const bool reuse = replay_ && !source_changed_;
  const Trajectory* gt = groundtruth_ ? &*groundtruth_ : nullptr;
  if (simulation_runs_) {
    replay_ = compare_runs(simulation_runs_->first, simulation_runs_->second, phase_at, table, gt);
  } else {
    replay_ = run_replay(source_, phase_at, table, gt, 0.02, reuse ? &*replay_ : nullptr);
  }
  source_changed_ = false;
  gated_rate_ = omega;
  // A simulation's runs are already in the world frame (each starts at its true pose): drawn as
  // they are, with their maps; other inputs are moved onto the ground truth by their ATE alignment.
  if (simulation_runs_) {
    shown_unfiltered_ = replay_->unfiltered.poses;
    shown_filtered_ = replay_->filtered.poses;
  } else {
    if (!reuse) {
      shown_unfiltered_ = aligned(replay_->unfiltered);
    }
    shown_filtered_ = aligned(replay_->filtered);
  }
  gt_edges_.clear();
  if (groundtruth_) {
    for (std::size_t i = 0; i + 1 < groundtruth_->poses.size(); ++i) {
      gt_edges_.emplace_back(i, i + 1);
    }
  }
  Trajectory map_extent;  // a simulation's view fits its maps too
  for (const RunMap* m : {&map_unfiltered_, &map_filtered_}) {
    for (const auto& p : m->points) {
      StampedPose q;
      q.position = p;
      map_extent.poses.push_back(q);
    }
  }
  bounds_ =
      render::bounds_of({&shown_unfiltered_, groundtruth_ ? &*groundtruth_ : nullptr, &map_extent});
  // Axes about the size of a typical step, but visible at the fitted zoom.
  std::vector<double> steps;
  const auto& p = shown_unfiltered_.poses;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    steps.push_back((p[i + 1].position - p[i].position).norm());
  }
  double step = bounds_.extent_m / 100.0;
  if (!steps.empty()) {
    std::nth_element(steps.begin(), steps.begin() + static_cast<long>(steps.size() / 2),
                     steps.end());
    step = steps[steps.size() / 2];
  }
  axis_length_m_ = std::clamp(1.5 * step, bounds_.extent_m / 200.0, bounds_.extent_m / 25.0);
  recolor();
}

void ReplayPanel::recolor() {
  colored_as_ = coloring;
  if (!replay_) {
    return;
  }
  const Replay& r = *replay_;
  const std::size_t n = r.unfiltered.poses.poses.size();
  double max_error = 0.0;
  for (const ReplaySide* s : {&r.unfiltered, &r.filtered}) {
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
    switch (coloring) {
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
  colors_unfiltered_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    colors_unfiltered_[i] = color_of(r.phase[i], r.trust[i], r.unfiltered, i);
  }
  colors_filtered_.resize(r.filtered_phase.size());
  for (std::size_t i = 0; i < r.filtered_phase.size(); ++i) {
    colors_filtered_[i] = color_of(r.filtered_phase[i], r.filtered_trust[i], r.filtered, i);
  }
}

void ReplayPanel::update(const TrustTable& workbench_table, long long revision, double omega) {
  if (!replay_) {
    return;
  }
  // A simulation's runs do not depend on the rule (only their colours do).
  const bool table_moved = !file_trust_ && revision != gated_revision_;
  const bool rate_moved = !phase_log_ && omega != gated_rate_;
  if (table_moved || rate_moved) {
    gate(workbench_table, omega);
  }
  gated_revision_ = revision;
  if (coloring != colored_as_) {
    recolor();
  }
}

void ReplayPanel::export_filtered(const std::string& path) const {
  if (!replay_) {
    throw InputError("replay", "", "expected a loaded replay to export");
  }
  if (simulation_runs_) {
    io::write_file_atomically(path, io::format_tum(simulation_runs_->second));
    return;
  }
  io::write_file_atomically(path, replay_->graph_input ? io::format_g2o(replay_->filtered_graph)
                                                       : io::format_tum(replay_->filtered.poses));
}

void ReplayPanel::draw(const TrustTable& workbench_table, long long revision, double omega,
                       std::string& status) {
  update(workbench_table, revision, omega);
  const float controls_w = 390.0f;
  ImGui::BeginChild("##replay_controls", ImVec2(controls_w, 0), false);
  controls(workbench_table, omega, status);
  ImGui::EndChild();
  ImGui::SameLine();
  ImGui::BeginChild("##replay_views", ImVec2(0, 0), false);
  if (replay_) {
    views(ImGui::GetContentRegionAvail());
  } else {
    ImGui::TextWrapped(
        "Open a TUM trajectory or a g2o pose graph with its phase source (a phase log, or the "
        "time of phase 0 of this gait) and, optionally, ground truth. Poses where the trust "
        "function is 0 are dropped; the filtered graph is drawn over the unfiltered one.");
  }
  ImGui::EndChild();
}

void ReplayPanel::controls(const TrustTable& workbench_table, double omega, std::string& status) {
  ImGui::PushItemWidth(-90);
  ImGui::InputTextWithHint("input", "TUM, g2o or a simulation folder", &files.input);
  ImGui::InputTextWithHint("stamps", "graph vertex times (optional)", &files.stamps);
  if (ImGui::RadioButton("phase log", files.use_phase_log)) {
    files.use_phase_log = true;
  }
  ImGui::SameLine();
  if (ImGui::RadioButton("gait + t0", !files.use_phase_log)) {
    files.use_phase_log = false;
  }
  if (files.use_phase_log) {
    ImGui::InputTextWithHint("log", "timestamp_s,phase CSV", &files.phase_log);
  } else {
    ImGui::InputDouble("t0 (s)", &files.t0_s, 0.0, 0.0, "%.6f");
  }
  ImGui::InputTextWithHint("truth", "ground truth (optional)", &files.groundtruth);
  if (ImGui::RadioButton("workbench rule", files.use_workbench_trust)) {
    files.use_workbench_trust = true;
  }
  ImGui::SameLine();
  if (ImGui::RadioButton("trust file", !files.use_workbench_trust)) {
    files.use_workbench_trust = false;
  }
  if (!files.use_workbench_trust) {
    ImGui::InputTextWithHint("table", "trust table file", &files.trust_file);
  }
  ImGui::PopItemWidth();
  if (ImGui::Button("Load")) {
    try {
      load(workbench_table, omega);
      gated_revision_ = -1;  // gate again with the live table next frame
      status = "replay: loaded " + files.input;
    } catch (const std::exception& e) {
      status = e.what();
    }
  }
  if (!replay_) {
    return;
  }
  ImGui::SameLine();
  ImGui::TextDisabled(simulation_runs_            ? "(simulation: its two odometry runs)"
                      : files.use_workbench_trust ? "(gated live by the Trust panel's rule)"
                                                  : "(gated by the table file)");
  ImGui::Separator();
  int layout_i = static_cast<int>(layout);
  ImGui::RadioButton("overlaid", &layout_i, 0);
  ImGui::SameLine();
  ImGui::RadioButton("side by side", &layout_i, 1);
  layout = static_cast<ReplayLayout>(layout_i);
  int color_i = static_cast<int>(coloring);
  ImGui::Text("colour by");
  ImGui::SameLine();
  ImGui::RadioButton("phase", &color_i, 0);
  ImGui::SameLine();
  ImGui::RadioButton("trust", &color_i, 1);
  ImGui::SameLine();
  ImGui::RadioButton("error", &color_i, 2);
  coloring = static_cast<ReplayColoring>(color_i);
  ImGui::Checkbox("pose axes", &axes);
  ImGui::SameLine();
  ImGui::Checkbox("ground truth", &show_groundtruth);
  if (simulation_runs_) {
    ImGui::SameLine();
    ImGui::Checkbox("maps", &show_maps_);
  }
  if (ImGui::Button("3D")) {
    camera = render::OrbitCamera{};
  }
  ImGui::SameLine();
  if (ImGui::Button("Top")) {
    camera.top();
  }
  ImGui::SameLine();
  if (ImGui::Button("Front")) {
    camera.front();
  }
  ImGui::SameLine();
  if (ImGui::Button("Fit")) {
    camera.zoom = 1.0;
    camera.pan_x = camera.pan_y = 0.0;
  }

  // Timeline: everything up to the chosen time is drawn; the last pose is marked.
  const auto& up = replay_->unfiltered.poses.poses;
  const double t_first = up.empty() ? 0.0 : up.front().timestamp_s;
  const double t_last = up.empty() ? 0.0 : up.back().timestamp_s;
  const double t_now = t_first + timeline * (t_last - t_first);
  char label[64];
  std::snprintf(label, sizeof label, "t = %.3f s", t_now);
  ImGui::SetNextItemWidth(-1);
  const double zero = 0.0, one = 1.0;
  ImGui::SliderScalar("##timeline", ImGuiDataType_Double, &timeline, &zero, &one, label);
  const std::size_t shown = visible_until(replay_->unfiltered.poses, t_now);
  if (shown > 0) {
    const std::size_t i = shown - 1;
    const double e = replay_->unfiltered.ate ? replay_->unfiltered.ate->error_m[i]
                                             : std::numeric_limits<double>::quiet_NaN();
    ImGui::Text("pose %zu: phase %.3f, G %.2f, error %s", i, replay_->phase[i], replay_->trust[i],
                std::isfinite(e) ? (std::to_string(e).substr(0, 6) + " m").c_str() : "-");
  }
  ImGui::Separator();
  statistics_table();
  ImGui::Separator();
  ImGui::SetNextItemWidth(-90);
  ImGui::InputText("##export", &export_path);
  ImGui::SameLine();
  if (ImGui::Button("Export")) {
    try {
      export_filtered(export_path);
      status = "replay: wrote " + export_path;
    } catch (const std::exception& e) {
      status = e.what();
    }
  }
}

void ReplayPanel::statistics_table() const {
  const Replay& r = *replay_;
  if (!ImGui::BeginTable(
          "##replay_stats", 3,
          ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
    return;
  }
  ImGui::TableSetupColumn("");
  ImGui::TableSetupColumn("unfiltered");
  ImGui::TableSetupColumn("filtered");
  ImGui::TableHeadersRow();
  auto row = [](const char* name, const std::string& a, const std::string& b) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(name);
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(a.c_str());
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(b.c_str());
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
  // Every error is shown with the number of associated pairs it was computed from.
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
  if (simulation_runs_) {
    auto map = [&](const RunMap& m) {
      return m.rms_m ? num(*m.rms_m, "%.4f m") + " [" + std::to_string(m.points.size()) + "]"
                     : std::string("-");
    };
    row("map rms [points]", map(map_unfiltered_), map(map_filtered_));
  }
  ImGui::EndTable();
  ImGui::Text("dropped %zu (no phase: %zu)", r.dropped, r.outside_phase_log);
  if (r.graph_input) {
    ImGui::Text("edges: %zu dropped, %zu bridged, %zu scaled", r.dropped_edges, r.bridged_edges,
                r.scaled_edges);
    if (r.unbridged_gaps) {
      ImGui::Text("%zu gaps could not be bridged", r.unbridged_gaps);
    }
  }
}

void ReplayPanel::views(ImVec2 size) {
  const auto& up = replay_->unfiltered.poses.poses;
  const double t_first = up.empty() ? 0.0 : up.front().timestamp_s;
  const double t_now = t_first + timeline * ((up.empty() ? 0.0 : up.back().timestamp_s) - t_first);
  render::PoseGraphLayer gt, unfiltered, filtered;
  if (groundtruth_ && show_groundtruth) {
    gt.poses = &*groundtruth_;
    gt.edges = &gt_edges_;
    gt.edge_color = IM_COL32(235, 235, 235, 255);
    gt.alpha = 0.5f;
    gt.axes = false;
    gt.visible = visible_until(*groundtruth_, t_now);
  }
  unfiltered.poses = &shown_unfiltered_;
  unfiltered.edges = &replay_->unfiltered.edges;
  unfiltered.loop = &replay_->unfiltered.loop;
  unfiltered.marker_colors = &colors_unfiltered_;
  unfiltered.axes = axes;
  unfiltered.edge_color = IM_COL32(150, 160, 190, 255);
  unfiltered.visible = visible_until(shown_unfiltered_, t_now);
  filtered.poses = &shown_filtered_;
  filtered.edges = &replay_->filtered.edges;
  filtered.loop = &replay_->filtered.loop;
  filtered.marker_colors = &colors_filtered_;
  filtered.axes = axes;
  filtered.edge_color = IM_COL32(90, 210, 240, 255);
  filtered.visible = visible_until(shown_filtered_, t_now);
  if (simulation_runs_ && show_maps_) {
    // The maps are in the world frame the runs started in (each run's first pose is true), so
    // they are drawn as they are, not moved by the runs' ATE alignments.
    if (layout == ReplayLayout::side_by_side) {  // overlaid, only the filtered map
      unfiltered.map_points = &map_unfiltered_.points;
      unfiltered.map_colors = &map_unfiltered_.colors;
    }
    filtered.map_points = &map_filtered_.points;
    filtered.map_colors = &map_filtered_.colors;
  }
  if (filtered.visible > 0) {
    filtered.highlight = filtered.visible - 1;
  }
  const render::PoseGraphViewStyle style;
  const float label_h = ImGui::GetTextLineHeightWithSpacing();
  if (layout == ReplayLayout::overlay) {
    unfiltered.alpha = 0.3f;
    ImGui::Text("unfiltered (faded) and filtered (bright)%s",
                simulation_runs_ ? ", world frame, ground truth white, filtered map"
                : groundtruth_   ? ", aligned onto the ground truth (white)"
                                 : "");
    std::vector<render::PoseGraphLayer> layers;
    if (gt.poses) {
      layers.push_back(gt);
    }
    layers.push_back(unfiltered);
    layers.push_back(filtered);
    last_draw = render::draw_pose_graph_view("##replay_view", ImVec2(size.x, size.y - label_h),
                                             layers, bounds_, axis_length_m_, camera, style, true);
  } else {
    const float w = 0.5f * (size.x - ImGui::GetStyle().ItemSpacing.x);
    if (unfiltered.visible > 0) {
      unfiltered.highlight = unfiltered.visible - 1;
    }
    ImGui::BeginGroup();
    ImGui::Text("unfiltered: %zu poses", shown_unfiltered_.poses.size());
    std::vector<render::PoseGraphLayer> left;
    if (gt.poses) {
      left.push_back(gt);
    }
    left.push_back(unfiltered);
    const auto a = render::draw_pose_graph_view("##replay_left", ImVec2(w, size.y - label_h), left,
                                                bounds_, axis_length_m_, camera, style, true);
    ImGui::EndGroup();
    ImGui::SameLine();
    ImGui::BeginGroup();
    ImGui::Text("filtered: %zu poses", shown_filtered_.poses.size());
    std::vector<render::PoseGraphLayer> right;
    if (gt.poses) {
      right.push_back(gt);
    }
    right.push_back(filtered);
    const auto b =
        render::draw_pose_graph_view("##replay_right", ImVec2(w, size.y - label_h), right, bounds_,
                                     axis_length_m_, camera, style, true);
    ImGui::EndGroup();
    last_draw = {a.axes_drawn + b.axes_drawn, a.edges_drawn + b.edges_drawn,
                 a.markers_drawn + b.markers_drawn, a.map_points_drawn + b.map_points_drawn};
  }
}

}  // namespace gaittrust::gui
