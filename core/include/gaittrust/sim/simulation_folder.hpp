#pragma once
// The folder `gaittrust simulate` writes (experiment.md): its file names and its report. The
// simulator writes it, the workbench's replay panel opens it; both go through this type, so a
// file name or a report key is spelled once (the report's reader and writer are
// io/simulation_report_file.hpp).
#include <filesystem>
#include <gaittrust/sim/motion_model.hpp>
#include <gaittrust/slam/graph_optimizer.hpp>
#include <gaittrust/slam/metrics.hpp>
#include <gaittrust/text/live_temporaries.hpp>
#include <map>
#include <memory>
#include <optional>
#include <string>

namespace gaittrust {

// The two visual-odometry runs: `unfiltered` fed every frame, `filtered` only those with G > 0.
enum class SimulationRun { unfiltered, filtered };
inline constexpr SimulationRun kSimulationRuns[] = {SimulationRun::unfiltered,
                                                    SimulationRun::filtered};
const char* simulation_run_name(SimulationRun run);  // "unfiltered", "filtered"

// The settings a simulation runs with, and so the values its report may hold: `gaittrust
// simulate` checks its options against these ranges, the report's reader its keys.
struct SettingRange {
  double lo, hi;
  bool contains(double v) const { return v >= lo && v <= hi; }  // false for NaN
};
inline constexpr SettingRange kSimulationSpeed_m_s{0.0, 2.0};
inline constexpr SettingRange kSimulationDuration_s{0.1, 3600.0};
inline constexpr SettingRange kSimulationFps{1.0, 120.0};
inline constexpr SettingRange kSimulationExposure_s{0.0, 1.0};
inline constexpr SettingRange kSimulationDwellFactor{1.0, 100.0};
inline constexpr SettingRange kSimulationStride_m{0.0, 2.0};  // metres per cycle

struct SimulationFolder {
  std::filesystem::path dir;

  std::filesystem::path report() const { return dir / "report.json"; }
  std::filesystem::path groundtruth() const { return dir / "groundtruth.tum"; }  // every frame
  std::filesystem::path phase_log() const { return dir / "phase.csv"; }          // every frame
  std::filesystem::path frames() const { return dir / "frames"; }  // with --save-frames
  // With physics motion: the physics run's report (locomote's report.json) and its virtual
  // chassis (TUM, at the run's sample rate).
  std::filesystem::path locomotion_report() const { return dir / "locomotion.json"; }
  std::filesystem::path chassis() const { return dir / "chassis.tum"; }
  // A run's tracked poses (TUM; absent when it tracked none), its pose graph (g2o; absent when
  // empty) and its fused map (PLY).
  std::filesystem::path trajectory(SimulationRun run) const;
  std::filesystem::path graph(SimulationRun run) const;
  std::filesystem::path map(SimulationRun run) const;
  // The same after optimising the run's pose graph (`unfiltered_optimized.g2o` ...): the
  // optimised vertices, their poses in time order, the map fused again with them. Absent with
  // the graph.
  std::filesystem::path optimized_trajectory(SimulationRun run) const;
  std::filesystem::path optimized_graph(SimulationRun run) const;
  std::filesystem::path optimized_map(SimulationRun run) const;
};

// Where a simulation writes its folder, as a whole: the files go into a new folder beside the
// target (staged()), which commit() swaps in for the target in one rename, so a reader sees the
// old folder or the new one, never a half-written one or a leftover of an earlier run beside the
// new report. Destroyed without commit(), it removes the staged folder and the target stays as it
// was. As the whole target is replaced, it must be missing, an empty folder or a simulation
// folder (its report.json a file); a symlink is followed to the folder it names. OutputError
// otherwise, from the constructor, before any work is done.
class SimulationFolderWrite {
 public:
  explicit SimulationFolderWrite(const std::filesystem::path& target);
  ~SimulationFolderWrite();
  SimulationFolderWrite(const SimulationFolderWrite&) = delete;
  SimulationFolderWrite& operator=(const SimulationFolderWrite&) = delete;

  const SimulationFolder& staged() const { return staged_; }
  void commit();  // throws OutputError; the target then stays as it was

 private:
  std::filesystem::path target_;
  SimulationFolder staged_;
  std::unique_ptr<io::LiveTemporary> live_;  // the staged folder goes if a signal ends the run
  bool committed_ = false;
};

// The constructor's checks of `target` alone, creating nothing (a command checks its outputs
// before it reads its inputs). Returns the folder that will be replaced (symlinks followed).
std::filesystem::path check_simulation_output(const std::filesystem::path& target);

// A run's pose-graph edges by what the front end matched (experiment.md): the frame against the
// odometry's keyframe, against one of the keyframes made just before that, or against one drawn
// from the whole past (the loop closures).
struct SimulationEdgeKinds {
  long long odometry = 0, recent_keyframe = 0, loop_closure = 0;
  long long total() const { return odometry + recent_keyframe + loop_closure; }
};

// The run after optimising its pose graph (graph_optimizer.hpp, from the graph file as written,
// its first vertex fixed, a robust kernel against wrong matches): the solver's numbers (chi2 plain,
// not robustified), how many edges end beyond the kernel's width (chi2 > width^2: the matches it
// treated as outliers), and the measures of the optimised poses and map.
struct SimulationOptimizedRun {
  double chi2_initial = 0.0, chi2_final = 0.0;
  int iterations = 0;
  bool converged = false;
  RobustKernel robust = RobustKernel::none;
  double robust_width = 0.0;  // with a kernel
  long long outlier_edges = 0;
  std::optional<AteResult> ate;  // from the optimised .tum as written
  std::optional<RpeResult> rpe;
  long long map_points = 0;
  std::optional<double> map_rms_m;
};

struct SimulationRunReport {
  long long frames_used = 0, tracking_failures = 0;
  std::map<std::string, long long> failure_reasons;  // reason -> frames
  long long vertices = 0, edges = 0;
  std::optional<AteResult> ate;  // from the files as written; none with fewer than 3 pairs
  std::optional<RpeResult> rpe;
  long long map_points = 0;
  std::optional<double> map_rms_m;  // distance of the map's points to the scene; none if empty
  // Format 2 on (none when read from a report of format 1, whose graphs were odometry chains):
  // edges by kind, and the optimised run (none when the run has no graph).
  std::optional<SimulationEdgeKinds> edges_by_kind;
  std::optional<SimulationOptimizedRun> optimized;
};

struct SimulationReport {
  std::string gait;
  MotionDirection direction = MotionDirection::forward;
  double speed_m_s = 0.05, duration_s = 20.0, fps = 30.0;  // simulate's defaults, in range
  unsigned seed = 0;
  int width = 640, height = 480;
  double exposure_s = 0.0;
  int blur_subframes = 1;
  double dwell_factor = 1.0;
  // Written only when they differ from constant motion and the gait's own phase, so a report of
  // constant motion is the one written before these existed.
  MotionKind motion = MotionKind::constant;
  double stride_m = kDefaultStride_m;         // with stride motion
  std::optional<double> timing_cycle_time_s;  // with --timing: the table's cycle
  long long frames = 0, trusted_frames = 0;
  SimulationRunReport unfiltered, filtered;

  SimulationRunReport& run(SimulationRun r) {
    return r == SimulationRun::unfiltered ? unfiltered : filtered;
  }
  const SimulationRunReport& run(SimulationRun r) const {
    return r == SimulationRun::unfiltered ? unfiltered : filtered;
  }
};

}  // namespace gaittrust
