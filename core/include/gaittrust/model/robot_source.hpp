#pragma once
// The robot a gait names (the gait file's robot.urdf and its options, formats.md; conventions.md
// section 18): a URDF path as written and how its chain is chosen. An empty urdf means the
// built-in alternating chain.
#include <string>
#include <vector>

namespace gaittrust {

struct RobotSource {
  std::string urdf;  // as written: relative paths are relative to the gait file's folder
  std::string head_link, tip_link, camera_link;  // empty: the defaults
  std::string camera_axis;                       // "+x" ... "-z"; empty: the default
  std::vector<double> joint_signs;               // +1 / -1 per joint; empty: all +1
  std::vector<double> joint_offsets_rad;         // per joint; empty: all 0

  bool empty() const { return urdf.empty(); }
  bool operator==(const RobotSource&) const = default;
};

}  // namespace gaittrust
