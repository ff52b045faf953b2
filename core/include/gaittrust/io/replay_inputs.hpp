#pragma once
// The files of a replay, read in one place with one set of rules for the command line and the
// workbench: the input is a TUM trajectory or a g2o graph (told apart by content; an edges-only
// graph gets its initial guess from its sequential edges); a graph may have vertex stamps, a
// trajectory may not; the phase comes from a phase log or from a gait's rate and the time of phase
// 0; the trust table from a file or from the caller; ground truth is optional. Everything is read
// before anything is returned, so a bad file (an InputError naming it) leaves the caller's
// previous inputs as they were.
#include <functional>
#include <gaittrust/io/point_cloud_file.hpp>
#include <gaittrust/sim/simulation_folder.hpp>
#include <gaittrust/slam/phase_log.hpp>
#include <gaittrust/slam/pose_graph.hpp>
#include <gaittrust/slam/replay.hpp>
#include <gaittrust/slam/trajectory.hpp>
#include <gaittrust/slam/vertex_trajectory.hpp>
#include <gaittrust/trust/trust.hpp>
#include <optional>
#include <string>
#include <vector>

namespace gaittrust {

enum class ReplayPhaseSource { phase_log, gait };

// The time of phase 0 lies where the readers accept time stamps: a NaN, an infinity or a time far
// beyond (where a double has no fraction of a cycle left) would give every pose a meaningless
// phase.
inline constexpr double kMaxAbsReplayT0_s = 1e12;

struct ReplayPaths {
  std::string input;   // TUM trajectory or g2o graph
  std::string stamps;  // graph vertex times (optional; with a trajectory an InputError)
  ReplayPhaseSource phase_source = ReplayPhaseSource::phase_log;
  std::string phase_log;    // phase_log source: required
  std::string gait;         // gait source: the gait file whose rate is used (empty: the caller's)
  double t0_s = 0.0;        // gait source: the time of phase 0, within +-kMaxAbsReplayT0_s
  std::string trust;        // trust table file (empty: the caller supplies the table)
  std::string groundtruth;  // optional
  // Read elsewhere (a ROS bag): used instead of the `input` file (as a trajectory) and of the
  // `phase_log` file.
  std::optional<Trajectory> input_trajectory;
  std::optional<PhaseLog> phase_log_values;
};

struct ReplayInputs {
  ReplaySource source;
  std::optional<PhaseLog> phase_log;               // phase_log source
  std::optional<double> gait_temporal_freq_rad_s;  // gait source with a gait file
  double t0_s = 0.0;
  std::optional<TrustTable> trust;  // from the trust file
  std::optional<Trajectory> groundtruth;
  std::vector<std::string> warnings;  // for the caller to show (e.g. a repeated time stamp)

  // The phase at a time: the log's, or frac((t - t0) omega / 2 pi) with the gait file's omega,
  // else `temporal_freq_rad_s` (the caller's gait). Refers to this object's phase log.
  std::function<std::optional<double>(double)> phase_at(double temporal_freq_rad_s) const;
};

ReplayInputs load_replay_inputs(const ReplayPaths& paths);

// A simulation folder opened for review: its two odometry runs (empty when a run tracked no
// frame), its phase log and ground truth, each run's map and the report (read strictly).
struct SimulationReplayInputs {
  Trajectory unfiltered, filtered;
  PhaseLog phase_log;
  Trajectory groundtruth;
  io::ColoredPoints unfiltered_map, filtered_map;  // empty when the folder has none
  SimulationReport report;
};

// Throws InputError naming the folder when it has no report, else naming the bad file (a run or
// the ground truth without time stamps, KITTI, is one: the review pairs poses with phases by time).
SimulationReplayInputs load_simulation_inputs(const SimulationFolder& folder);

// Whether `path` is a simulation folder: a directory with a report.json (the workbench's drop asks
// too). A directory without one is an InputError naming it; anything else (a file, a missing path)
// is not a folder: false.
bool is_simulation_folder(const std::string& path);

// A replay opened from its input path, the one entry point of the command line and the workbench:
// a simulation folder (is_simulation_folder) opens with load_simulation_inputs, its phase log and
// ground truth moved into `inputs` and the trust table read from paths.trust when given (the other
// paths are the folder's own); any other input, or paths.input_trajectory, with
// load_replay_inputs.
struct OpenedReplay {
  ReplayInputs inputs;
  std::optional<SimulationReplayInputs> simulation;  // a simulation folder: its runs, maps, report
};
OpenedReplay open_replay(const ReplayPaths& paths);

// Vertex times for a graph from a stamps file (empty path: none, the id is the time); every vertex
// must have one (InputError naming the file and the vertex).
VertexStamps load_graph_vertex_stamps(const std::string& path, const PoseGraph& graph,
                                      bool other_ids = false);

}  // namespace gaittrust
