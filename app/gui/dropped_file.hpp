#pragma once
// What a file dropped on the workbench is, told by its content (not its name alone): a gait file
// or a session opens as the document, a trust table or a curve CSV becomes the plot's overlay, a
// phase log goes to the replay panel's phase source, a KITTI times.txt to its stamps, and a
// TUM/KITTI trajectory, a g2o graph or a simulation folder opens in the replay panel. Uses core's
// readers' own tests (looks_like_g2o, the formats' "format" keys, the trajectory parser); no ImGui.
#include <string>

namespace gaittrust::gui {

enum class DroppedKind {
  gait,
  session,
  trust_table,
  phase_log,
  replay_input,
  replay_folder,
  curve_csv,      // `gaittrust curve` output (a recorded curve or a model's): the plot's overlay
  replay_stamps,  // one time per row, increasing (KITTI's times.txt): the replay's stamps
  robot,          // a URDF robot description (XML with a <robot> element)
  joint_log,      // a joint-log CSV: joint angles in radians and a time column (formats.md)
};

// Throws InputError naming the file when it is none of them (or cannot be read).
DroppedKind classify_dropped_file(const std::string& path);

}  // namespace gaittrust::gui
