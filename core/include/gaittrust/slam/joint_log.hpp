#pragma once
// A joint log (formats.md "Joint logs"): the robot's joint angles over time, one row per sample,
// as a lab records them (joint commands or measured joint states). Its reader is
// io/joint_log_file.hpp; what the robot did is slam/joint_log_curve.hpp.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace gaittrust {

struct JointLog {
  std::string source;                    // the file, for messages
  std::vector<std::string> joint_names;  // from the header; empty without one
  std::vector<double> time_s;            // strictly increasing, as in the log (Unix time is normal)
  std::vector<double> angles_rad;        // row-major: rows() x joints
  std::vector<std::size_t> line_of_row;  // each row's line in the file, for messages
  int joints = 0;

  std::size_t rows() const { return time_s.size(); }
  std::span<const double> row(std::size_t i) const {
    return {angles_rad.data() + i * static_cast<std::size_t>(joints),
            static_cast<std::size_t>(joints)};
  }
};

}  // namespace gaittrust
