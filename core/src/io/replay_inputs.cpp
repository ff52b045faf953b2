#include <algorithm>
#include <cmath>
#include <filesystem>
#include <gaittrust/error.hpp>
#include <gaittrust/io/g2o_file.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/io/phase_log_file.hpp>
#include <gaittrust/io/replay_inputs.hpp>
#include <gaittrust/io/simulation_report_file.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/io/vertex_stamps.hpp>
#include <gaittrust/slam/gating.hpp>
#include <gaittrust/slam/graph_algebra.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <gaittrust/text/number_format.hpp>

namespace gaittrust {

namespace {

void require_stamped(const Trajectory& t, const std::string& path) {
  if (!t.stamped) {
    throw InputError(path, "", "expected time stamps (TUM), got KITTI poses");
  }
}

// KITTI poses take their times from a stamps file (KITTI's times.txt: one time per row, or `row
// time` rows, or a TUM file), row k for pose k; the times must increase, as TUM's do.
void stamp_kitti_poses(Trajectory& t, const std::string& trajectory_path,
                       const std::string& stamps_path) {
  if (stamps_path.empty()) {
    throw InputError(trajectory_path, "",
                     "expected time stamps (TUM), got KITTI poses: give their times as a stamps "
                     "file (KITTI's times.txt, one time per row)");
  }
  std::vector<long long> rows(t.poses.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    rows[k] = static_cast<long long>(k);
  }
  const VertexStamps stamps = io::read_vertex_stamps(stamps_path, rows);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto it = stamps.find(rows[k]);
    if (it == stamps.end()) {
      throw InputError(stamps_path, "", "expected a time stamp for pose row " + std::to_string(k));
    }
    if (k > 0 && !(it->second > t.poses[k - 1].timestamp_s)) {
      throw InputError(stamps_path, "",
                       "expected increasing time stamps, row " + std::to_string(k) +
                           " is not after row " + std::to_string(k - 1));
    }
    t.poses[k].timestamp_s = it->second;
  }
  t.stamped = true;
}

}  // namespace

VertexStamps load_graph_vertex_stamps(const std::string& path, const PoseGraph& graph,
                                      bool other_ids) {
  if (path.empty()) {
    return {};
  }
  std::vector<long long> ids;
  for (const auto& v : graph.vertices) {
    ids.push_back(v.id);
  }
  std::sort(ids.begin(), ids.end());
  auto stamps = io::read_vertex_stamps(path, ids, other_ids);
  for (long long id : ids) {
    if (!stamps.count(id)) {
      throw InputError(path, "", "expected a time stamp for vertex " + std::to_string(id));
    }
  }
  return stamps;
}

ReplayInputs load_replay_inputs(const ReplayPaths& paths) {
  if (paths.input.empty() && !paths.input_trajectory) {
    throw InputError("replay", "", "expected a trajectory or graph file");
  }
  ReplayInputs in;
  const std::string text = paths.input_trajectory ? "" : io::read_text_file(paths.input);
  if (paths.input_trajectory) {
    if (!paths.stamps.empty()) {
      throw InputError("--stamps", "", "expected a g2o graph with --stamps, got a trajectory");
    }
    in.source.trajectory = *paths.input_trajectory;
    in.warnings = in.source.trajectory->warnings;
  } else if (io::looks_like_g2o(text)) {
    in.source.graph = io::parse_g2o(text, paths.input);
    initial_guess_from_sequential_edges(*in.source.graph);
    in.source.stamps = load_graph_vertex_stamps(paths.stamps, *in.source.graph);
  } else {
    in.source.trajectory = io::parse_trajectory(text, paths.input);
    in.warnings = in.source.trajectory->warnings;
    if (!in.source.trajectory->stamped) {
      stamp_kitti_poses(*in.source.trajectory, paths.input, paths.stamps);
    } else if (!paths.stamps.empty()) {
      throw InputError("--stamps", "",
                       "expected a g2o graph or KITTI poses with --stamps, got a TUM trajectory");
    }
  }
  if (!paths.trust.empty()) {
    in.trust = io::read_trust_file(paths.trust);
  }
  if (paths.phase_source == ReplayPhaseSource::phase_log) {
    if (paths.phase_log_values) {
      in.phase_log = *paths.phase_log_values;
    } else if (paths.phase_log.empty()) {
      throw InputError("replay", "", "expected a phase log file");
    } else {
      in.phase_log = io::read_phase_log(paths.phase_log);
    }
  } else {
    if (!(std::abs(paths.t0_s) <= kMaxAbsReplayT0_s)) {
      throw InputError("t0", "",
                       "expected the time of phase 0 within -1e12 .. 1e12 s, got " +
                           io::format_number(paths.t0_s));
    }
    in.t0_s = paths.t0_s;
    if (!paths.gait.empty()) {
      in.gait_temporal_freq_rad_s = io::read_gait_file(paths.gait).temporal_freq_rad_s;
    }
  }
  if (!paths.groundtruth.empty()) {
    in.groundtruth = io::read_trajectory_file(paths.groundtruth);
    require_stamped(*in.groundtruth, paths.groundtruth);
  }
  return in;
}

SimulationReplayInputs load_simulation_inputs(const SimulationFolder& folder) {
  namespace fs = std::filesystem;
  if (!fs::exists(folder.report())) {
    throw InputError(folder.dir.string(), "", "expected a simulation folder (one with a report.json)");
  }
  SimulationReplayInputs in;
  in.report = io::read_simulation_report(folder.report().string());
  for (SimulationRun run : kSimulationRuns) {
    const bool u = run == SimulationRun::unfiltered;
    if (fs::exists(folder.trajectory(run))) {
      Trajectory& t = u ? in.unfiltered : in.filtered;
      t = io::read_trajectory_file(folder.trajectory(run).string());
      require_stamped(t, folder.trajectory(run).string());
    }
    if (fs::exists(folder.map(run))) {
      (u ? in.unfiltered_map : in.filtered_map) = io::read_ply_file(folder.map(run).string());
    }
  }
  in.phase_log = io::read_phase_log(folder.phase_log().string());
  in.groundtruth = io::read_trajectory_file(folder.groundtruth().string());
  require_stamped(in.groundtruth, folder.groundtruth().string());
  return in;
}

bool is_simulation_folder(const std::string& path) {
  std::error_code ec;
  if (path.empty() || !std::filesystem::is_directory(path, ec)) {
    return false;
  }
  // As load_simulation_inputs judges it: a report that is there but broken is its error to name.
  if (!std::filesystem::exists(SimulationFolder{path}.report(), ec)) {
    throw InputError(path, "", "expected a simulation folder (one with a report.json)");
  }
  return true;
}

OpenedReplay open_replay(const ReplayPaths& paths) {
  OpenedReplay opened;
  if (paths.input_trajectory || !is_simulation_folder(paths.input)) {
    opened.inputs = load_replay_inputs(paths);
    return opened;
  }
  SimulationReplayInputs sim = load_simulation_inputs(SimulationFolder{paths.input});
  if (!paths.trust.empty()) {
    opened.inputs.trust = io::read_trust_file(paths.trust);
  }
  opened.inputs.phase_log = std::move(sim.phase_log);
  opened.inputs.groundtruth = std::move(sim.groundtruth);
  opened.simulation = std::move(sim);
  return opened;
}

std::function<std::optional<double>(double)> ReplayInputs::phase_at(
    double temporal_freq_rad_s) const {
  if (phase_log) {
    const PhaseLog* log = &*phase_log;
    return [log](double t) { return log->phase_at(t); };
  }
  return gait_phase_source(gait_temporal_freq_rad_s.value_or(temporal_freq_rad_s), t0_s);
}

}  // namespace gaittrust
