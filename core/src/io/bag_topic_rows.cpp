#include <algorithm>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/io/bag_topic_rows.hpp>
#include <gaittrust/io/joint_log_file.hpp>
#include <gaittrust/text/number_format.hpp>
#include <set>

namespace gaittrust::io {

std::string without_leading_slash(std::string_view name) {
  return std::string(!name.empty() && name.front() == '/' ? name.substr(1) : name);
}

StampedPose pose_of_fields(double stamp_s, const std::array<double, 7>& f) {
  StampedPose p;
  p.timestamp_s = stamp_s;
  p.position = Eigen::Vector3d(f[0], f[1], f[2]);
  p.orientation = Eigen::Quaterniond(f[6], f[3], f[4], f[5]);
  return p;
}

JointLog joint_log_of_states(const std::string& source,
                             std::vector<std::pair<JointStateMessage, std::size_t>> states) {
  // Header stamps, not arrival order, place the rows.
  std::stable_sort(states.begin(), states.end(),
                   [](const auto& a, const auto& b) { return a.first.stamp_s < b.first.stamp_s; });
  JointLog log;
  log.source = source;
  if (states.empty()) {
    throw InputError(source, "", "expected messages on the topic, got none");
  }
  log.joint_names = states.front().first.names;
  log.joints = static_cast<int>(log.joint_names.size());
  for (const auto& [m, k] : states) {
    const std::string where = "message " + std::to_string(k);
    if (m.position_rad.size() != m.names.size()) {
      throw InputError(source, where,
                       "expected one position per joint name, got " +
                           std::to_string(m.position_rad.size()) + " positions for " +
                           std::to_string(m.names.size()) + " names");
    }
    if (m.names.size() != log.joint_names.size()) {
      throw InputError(source, where,
                       "expected the " + std::to_string(log.joints) +
                           " joints of the first message, got " + std::to_string(m.names.size()));
    }
    if (!log.time_s.empty() && log.time_s.back() == m.stamp_s) {
      log.time_s.pop_back();  // a repeated stamp: the later message kept, as for poses
      log.line_of_row.pop_back();
      log.angles_rad.resize(log.angles_rad.size() - log.joint_names.size());
    }
    for (const auto& name : log.joint_names) {
      const auto it = std::find(m.names.begin(), m.names.end(), name);
      if (it == m.names.end()) {
        throw InputError(source, where,
                         "expected joint '" + name + "' (in the first message), got none");
      }
      log.angles_rad.push_back(m.position_rad[static_cast<std::size_t>(it - m.names.begin())]);
    }
    log.time_s.push_back(m.stamp_s);
    log.line_of_row.push_back(k);
  }
  if (log.joints == 0) {
    throw InputError(source, "message 0", "expected joint names and positions, got none");
  }
  check_joint_log(log, "message");
  return log;
}

Trajectory trajectory_of_poses(
    const std::string& source, const std::string& where,
    const std::vector<std::pair<std::vector<FramedPose>, std::string>>& messages, bool tf,
    const std::string& parent, const std::string& child) {
  std::vector<StampedPose> poses;
  std::set<std::string> pairs_seen;  // for the message when no transform matches
  for (const auto& [decoded, message_where] : messages) {
    for (FramedPose f : decoded) {
      if (tf && (f.parent_frame != parent || f.child_frame != child)) {
        if (pairs_seen.size() < 20) {
          pairs_seen.insert(f.parent_frame + " -> " + f.child_frame);
        }
        continue;
      }
      const Eigen::Quaterniond& q = f.pose.orientation;
      if (!f.pose.position.allFinite() || !(q.norm() >= 1e-12 && std::isfinite(q.norm()))) {
        throw InputError(source, message_where,
                         "expected a finite position and a non-zero quaternion of finite length");
      }
      f.pose.orientation.normalize();
      poses.push_back(f.pose);
    }
  }
  if (poses.empty()) {
    std::string list;
    for (const auto& p : pairs_seen) {
      list += (list.empty() ? "" : ", ") + p;
    }
    throw InputError(source, where,
                     "expected transforms from " + parent + " to " + child + ", got only " +
                         (list.empty() ? std::string("empty messages") : list));
  }
  // Header stamps, not arrival order, place the poses.
  std::stable_sort(poses.begin(), poses.end(), [](const StampedPose& a, const StampedPose& b) {
    return a.timestamp_s < b.timestamp_s;
  });
  Trajectory traj;
  for (const auto& p : poses) {
    if (!traj.poses.empty() && traj.poses.back().timestamp_s == p.timestamp_s) {
      traj.warnings.push_back(source + ": " + where + ": repeated stamp " +
                              format_number(p.timestamp_s) + ", keeping the later message");
      traj.poses.back() = p;
      continue;
    }
    traj.poses.push_back(p);
  }
  return traj;
}

}  // namespace gaittrust::io
