#pragma once
// Joint-log CSV files (formats.md "Joint logs"): one row per sample, joint angles in radians and
// one time column in seconds, with or without a header line.
#include <gaittrust/slam/joint_log.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace gaittrust::io {

// Which columns are what (curve --time-column, --joint-columns, --joints).
struct JointLogColumns {
  // "auto": by header name (time, t, stamp, timestamp, time_s) or else by content (the one
  // strictly increasing column that cannot be a joint angle); a 1-based column number; or a
  // header name.
  std::string time_column = "auto";
  std::string joint_columns;             // "A:B", 1-based and inclusive; empty: every other column
  std::vector<std::string> joint_names;  // by header name, in gait joint order (needs a header)
};

// Time steps above this are a gap in the recording: an error naming both lines.
inline constexpr double kMaxJointLogGap_s = 1.0;

// InputError naming `source`, the line and the column for a ragged row, a text or non-finite
// cell, time going backwards or standing still, a gap over kMaxJointLogGap_s, fewer than two rows,
// an ambiguous or missing time column (naming the flag that decides), or a column choice that
// does not fit the file.
JointLog parse_joint_log(std::string_view text, const std::string& source,
                         const JointLogColumns& columns);
JointLog read_joint_log(const std::string& path, const JointLogColumns& columns);

// The rules of every joint log, whatever it was read from (a bag's messages too): at least two
// rows, times within +-1e12 s that increase by at most kMaxJointLogGap_s, angles within +-4 pi.
// InputError naming log.source and the row as `row_word` line_of_row[r] ("line 7", "message 3").
void check_joint_log(const JointLog& log, const std::string& row_word);

// The joints called `names`, in that order (a bag's JointState names onto a URDF's joints):
// InputError naming log.source and the first name the log lacks (`what` says who asked).
JointLog select_joints_by_name(const JointLog& log, const std::vector<std::string>& names,
                               const std::string& what);

}  // namespace gaittrust::io
