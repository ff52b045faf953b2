#pragma once
// Trajectory files (formats.md): TUM `timestamp tx ty tz qx qy qz qw` with `#` comments (RGBDSLAM's
// header line included) or KITTI poses (12 numbers a line, a row-major 3x4 matrix), told apart by
// the first data line, or EuRoC MAV ground truth CSV (`#timestamp [ns], p_RS_R_x [m], ...`:
// integer nanosecond stamps, position, quaternion w x y z, optionally 9 more values), told apart by
// its header comment or its 17 comma-separated values. Quaternions are normalised; a zero
// quaternion, NaN, a wrong token count or a decreasing time stamp is an InputError naming the file
// and line. A repeated time stamp keeps its last row and adds a warning.
#include <gaittrust/slam/trajectory.hpp>
#include <string>
#include <string_view>

namespace gaittrust::io {

Trajectory parse_trajectory(std::string_view text, const std::string& source);
Trajectory read_trajectory_file(const std::string& path);
std::string format_tum(const Trajectory& trajectory);

}  // namespace gaittrust::io
