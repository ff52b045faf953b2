#pragma once
// What the bag options take from an MCAP file (a ROS 2 bag; formats.md "MCAP"): poses, joint
// states and strings, each topic's schema checked against the layout decoded (a schema that does
// not match is an InputError naming the topic), the rules of the ROS 1 bag readers kept
// (io/bag_topic_rows.hpp).
#include <gaittrust/slam/joint_log.hpp>
#include <gaittrust/slam/phase_log.hpp>
#include <gaittrust/slam/trajectory.hpp>
#include <string>

namespace gaittrust::io {

// geometry_msgs/msg/PoseStamped, nav_msgs/msg/Odometry or tf2_msgs/msg/TFMessage (with `parent`
// and `child` frames, which the other types must not have): poses at their header stamps.
Trajectory read_mcap_trajectory(const std::string& path, const std::string& topic,
                                const std::string& parent, const std::string& child);

// sensor_msgs/msg/JointState: one row per message at its header stamp, "message K" naming rows.
JointLog read_mcap_joint_log(const std::string& path, const std::string& topic);

// std_msgs/msg/String: the last message's text (a latched /robot_description has one).
std::string read_mcap_string(const std::string& path, const std::string& topic);

// Not read from MCAP yet (ROS 2 has no std_msgs Float64 phase convention to follow): an
// InputError naming the topic and what to use instead.
PhaseLog read_mcap_phase_log(const std::string& path, const std::string& topic);

}  // namespace gaittrust::io
