#pragma once
// The replay panel: open a trajectory, a pose graph or a `gaittrust simulate` folder with its phase
// source (a phase log, or the workbench gait's rate and the time of phase 0), optional ground truth
// and vertex stamps; gate it by the workbench's live trust table (or a trust file); draw the
// unfiltered and filtered graphs overlaid or side by side, coloured by phase, trust or error; scrub
// a timeline; compare counts, path length, ATE and RPE; export the filtered result. Plain ImGui, no
// window code.
#include <gaittrust/io/vertex_stamps.hpp>
#include <gaittrust/render/orbit_camera.hpp>
#include <gaittrust/render/pose_graph_view.hpp>
#include <gaittrust/slam/gating.hpp>
#include <gaittrust/slam/pose_graph.hpp>
#include <gaittrust/slam/replay.hpp>
#include <gaittrust/trust.hpp>
#include <optional>
#include <string>

namespace gaittrust::gui {

struct ReplayFiles {
  std::string input;      // TUM trajectory or g2o graph
  std::string stamps;     // graph vertex times (optional)
  std::string phase_log;  // used when use_phase_log
  double t0_s = 0.0;      // else phase(t) = frac((t - t0) omega / 2 pi), omega of the gait
  bool use_phase_log = true;
  std::string groundtruth;  // optional
  std::string trust_file;   // used when !use_workbench_trust
  bool use_workbench_trust = true;
};

enum class ReplayLayout { overlay, side_by_side };
enum class ReplayColoring { phase, trust, error };
enum class ReplayViewpoint { orbit, top, front };

class ReplayPanel {
 public:
  bool open = false;
  ReplayFiles files;
  ReplayLayout layout = ReplayLayout::overlay;
  ReplayColoring coloring = ReplayColoring::phase;
  bool axes = true;
  bool show_groundtruth = true;
  double timeline = 1.0;                               // fraction of the time span shown
  render::OrbitCamera camera{-90.0, 90.0, 1.0, 0, 0};  // from the top
  std::string export_path;
  render::PoseGraphViewStats last_draw;

  // Reads the files (throws InputError naming the file) and gates them.
  void load(const TrustTable& workbench_table, double temporal_freq_rad_s);
  // Gates again with the current table or gait rate when they changed since the last gating.
  void update(const TrustTable& workbench_table, long long revision, double temporal_freq_rad_s);
  bool loaded() const { return replay_.has_value(); }
  const Replay& replay() const { return *replay_; }
  // Writes the filtered trajectory (TUM) or graph (g2o) atomically.
  void export_filtered(const std::string& path) const;

  // The panel's contents (the caller has begun a window). Messages go to `status`.
  void draw(const TrustTable& workbench_table, long long revision, double temporal_freq_rad_s,
            std::string& status);

 private:
  void gate(const TrustTable& workbench_table, double temporal_freq_rad_s);
  void load_simulation_folder(const TrustTable& workbench_table, double temporal_freq_rad_s);
  void recolor();
  void controls(const TrustTable& workbench_table, double temporal_freq_rad_s, std::string& status);
  void statistics_table() const;
  void views(ImVec2 size);

  ReplaySource source_;
  // A simulation folder: its unfiltered and filtered odometry runs, compared as they are.
  std::optional<std::pair<Trajectory, Trajectory>> simulation_runs_;
  // Its maps (each run's fused point cloud) and their errors from report.json.
  struct RunMap {
    std::vector<Eigen::Vector3d> points;
    std::vector<ImU32> colors;
    std::optional<double> rms_m;
  };
  RunMap map_unfiltered_, map_filtered_;
  bool show_maps_ = true;
  bool source_changed_ = true;
  std::optional<PhaseLog> phase_log_;
  std::optional<Trajectory> groundtruth_;
  std::optional<TrustTable> file_trust_;
  std::optional<Replay> replay_;
  // What is drawn: each side aligned onto the ground truth when there is one.
  Trajectory shown_unfiltered_, shown_filtered_;
  std::vector<std::pair<std::size_t, std::size_t>> gt_edges_;
  std::vector<ImU32> colors_unfiltered_, colors_filtered_;
  render::SceneBounds bounds_;
  double axis_length_m_ = 0.05;
  long long gated_revision_ = -1;
  double gated_rate_ = 0.0;
  ReplayColoring colored_as_ = ReplayColoring::phase;
};

}  // namespace gaittrust::gui
