#pragma once
// The rows a bag topic gives, whichever bag format (ROS 1 or MCAP) its messages came from: a joint
// log of sensor_msgs/JointState messages and a trajectory of poses, with the same rules for both.
#include <array>
#include <cstddef>
#include <gaittrust/slam/joint_log.hpp>
#include <gaittrust/slam/trajectory.hpp>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace gaittrust::io {

// A ROS topic or frame name as bags compare them: without a leading '/' ("/tf" is "tf").
std::string without_leading_slash(std::string_view name);

// sensor_msgs/JointState, decoded: velocity and effort are not kept.
struct JointStateMessage {
  double stamp_s = 0.0;
  std::vector<std::string> names;
  std::vector<double> position_rad;
};

// Each message's positions in the first message's name order (publishers may change the order),
// the messages sorted by stamp (a repeated stamp keeps the later message); `states` pairs each
// message with its index in the topic, which line_of_row holds. InputError naming `source` and
// "message K" for names that differ from the first message's, positions not one per name, or what
// check_joint_log refuses.
JointLog joint_log_of_states(const std::string& source,
                             std::vector<std::pair<JointStateMessage, std::size_t>> states);

// A Pose's (or a Transform's) seven numbers as serialised, x y z then qx qy qz qw, at a stamp;
// the quaternion as stored (trajectory_of_poses checks and normalises it).
StampedPose pose_of_fields(double stamp_s, const std::array<double, 7>& fields);

// A pose in a parent frame (PoseStamped's header frame, Odometry's and tf's child frame), its
// frames without a leading '/'.
struct FramedPose {
  std::string parent_frame, child_frame;
  StampedPose pose;
};

// The poses of a topic's messages (tf: those from `parent` to `child`, both non-empty exactly
// when `tf`), sorted by stamp, the quaternion normalised; a repeated stamp keeps the later
// message with a warning. InputError naming `source`, `where` (the topic) and the message for a
// non-finite pose, or when no transform matched (the frame pairs seen listed).
Trajectory trajectory_of_poses(
    const std::string& source, const std::string& where,
    const std::vector<std::pair<std::vector<FramedPose>, std::string>>& messages, bool tf,
    const std::string& parent, const std::string& child);

}  // namespace gaittrust::io
