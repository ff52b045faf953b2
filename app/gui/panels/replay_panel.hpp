#pragma once
// The replay panel, the view of a ReplayModel (replay_model.hpp): the files to open with their
// phase source (a phase log, or the workbench gait's rate and the time of phase 0), ground truth,
// vertex stamps and trust source; the unfiltered and filtered graphs overlaid or side by side,
// coloured by phase, trust or error; a timeline; the statistics; the export of the filtered
// result. Plain ImGui, no window code. Its state-changing controls (load, export, re-gate) are
// the calls load(), export_filtered() and update() on this class, which forward to the model.
#include <array>
#include <gaittrust/render/orbit_camera.hpp>
#include <gaittrust/render/pose_graph_view.hpp>
#include <gaittrust/slam/replay.hpp>
#include <gaittrust/trust/trust.hpp>
#include <map>
#include <string>
#include <vector>

#include "gui/replay_model.hpp"

namespace gaittrust::gui {

enum class ReplayLayout { overlay, side_by_side };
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
  std::string optimized_export_path = "optimized.g2o";
  render::PoseGraphViewStats last_draw;
  render::SceneBounds last_framed;  // what the view last framed (at zoom 1)
  // Where named widgets were last drawn ("replay view", "replay Fit", "replay maps"): x0 y0 x1
  // y1 in pixels, for the workbench's DrawnFrame::items (tests click them).
  const std::map<std::string, std::array<float, 4>>& items() const { return items_; }

  // Reads `files` (throws InputError naming the file; the loaded replay stays) and gates them;
  // returns the readers' warnings.
  std::vector<std::string> load(const TrustTable& workbench_table, double temporal_freq_rad_s);
  // Gates again with the current table or gait rate when they changed since the last gating.
  void update(const TrustTable& workbench_table, long long revision, double temporal_freq_rad_s);
  bool loaded() const { return model_.loaded(); }
  const Replay& replay() const { return model_.replay(); }
  const ReplayModel& model() const { return model_; }
  // Writes the filtered trajectory (TUM) or graph (g2o) atomically.
  void export_filtered(const std::string& path) const { model_.export_filtered(path); }
  // A graph's optimisation (in the background; the model's): shown or not, waited for, exported.
  void set_show_optimized(bool on) { model_.set_show_optimized(on); }
  void wait_for_optimization() { model_.wait_for_optimization(); }
  void export_optimized(const std::string& path, bool filtered) const {
    model_.export_optimized(path, filtered);
  }

  // The panel's contents (the caller has begun a window). Messages go to `status`.
  void draw(const TrustTable& workbench_table, long long revision, double temporal_freq_rad_s,
            std::string& status);

 private:
  void controls(const TrustTable& workbench_table, double temporal_freq_rad_s, std::string& status);
  // The parts of the controls, top to bottom.
  void input_fields();
  void load_button(const TrustTable& workbench_table, double temporal_freq_rad_s,
                   std::string& status);
  void view_options();
  void camera_buttons();
  void timeline_slider();
  void export_buttons(std::string& status);
  void statistics_table() const;
  float statistics_width() const;  // the table's width with no cell cut (0 before a load)
  void views(ImVec2 size);

  void note_item(const char* name);

  ReplayModel model_;
  bool show_maps_ = true;
  std::map<std::string, std::array<float, 4>> items_;
};

}  // namespace gaittrust::gui
