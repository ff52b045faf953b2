#pragma once
// The folder `gaittrust simulate` writes (experiment.md): its file names and its report. The
// simulator writes it, the workbench's replay panel opens it; both go through this type, so a
// file name or a report key is spelled once (the report's reader and writer are
// io/simulation_report_file.hpp).
#include <filesystem>
#include <gaittrust/sim/motion_model.hpp>
#include <gaittrust/slam/metrics.hpp>
#include <map>
#include <optional>
#include <string>

namespace gaittrust {

// The two visual-odometry runs: `unfiltered` fed every frame, `filtered` only those with G > 0.
enum class SimulationRun { unfiltered, filtered };
inline constexpr SimulationRun kSimulationRuns[] = {SimulationRun::unfiltered,
                                                    SimulationRun::filtered};
const char* simulation_run_name(SimulationRun run);  // "unfiltered", "filtered"

struct SimulationFolder {
  std::filesystem::path dir;

  std::filesystem::path report() const { return dir / "report.json"; }
  std::filesystem::path groundtruth() const { return dir / "groundtruth.tum"; }  // every frame
  std::filesystem::path phase_log() const { return dir / "phase.csv"; }          // every frame
  std::filesystem::path frames() const { return dir / "frames"; }  // with --save-frames
  // A run's tracked poses (TUM; absent when it tracked none), its pose graph (g2o; absent when
  // empty) and its fused map (PLY).
  std::filesystem::path trajectory(SimulationRun run) const;
  std::filesystem::path graph(SimulationRun run) const;
  std::filesystem::path map(SimulationRun run) const;
};

struct SimulationRunReport {
  long long frames_used = 0, tracking_failures = 0;
  std::map<std::string, long long> failure_reasons;  // reason -> frames
  long long vertices = 0, edges = 0;
  std::optional<AteResult> ate;  // from the files as written; none with fewer than 3 pairs
  std::optional<RpeResult> rpe;
  long long map_points = 0;
  std::optional<double> map_rms_m;  // distance of the map's points to the scene; none if empty
};

struct SimulationReport {
  std::string gait;
  MotionDirection direction = MotionDirection::forward;
  double speed_m_s = 0.0, duration_s = 0.0, fps = 0.0;
  unsigned seed = 0;
  int width = 640, height = 480;
  double exposure_s = 0.0;
  int blur_subframes = 1;
  double dwell_factor = 1.0;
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
