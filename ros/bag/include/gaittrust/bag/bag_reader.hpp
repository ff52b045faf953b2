#pragma once
// Trajectories and phase logs from ROS 1 bags, for replay, ate and rpe (docs/ros.md); joint logs
// for curve. An MCAP file (a ROS 2 bag, told by its magic bytes) is read by core's MCAP reader
// instead (io/mcap_topics.hpp), without the plug-in. This library
// is the only place that knows rosbag: core stays ROS-free. Built with Debian's rosbag_storage
// when CMake finds it; otherwise every reader throws InputError saying the program was built
// without rosbag support (rosbag_support() tells which).
//
// Messages are decoded from their serialised bytes (the layouts are fixed by their md5 sums), so
// no message headers are needed; a message shorter than its type is an InputError naming the bag,
// the topic and the message's index. A bag that does not open, is truncated or lacks the topic is
// an InputError naming the bag and the topic.
#include <gaittrust/slam/joint_log.hpp>
#include <gaittrust/slam/phase_log.hpp>
#include <gaittrust/slam/trajectory.hpp>
#include <string>

namespace gaittrust::bag {

bool rosbag_support();

struct BagPoseTopic {
  std::string topic;  // "/pose" and "pose" name the same topic
  // tf2_msgs/TFMessage (or tf/tfMessage) only: the transform from parent_frame to child_frame
  // (direct transforms only, leading '/' ignored); must be empty for the other types.
  std::string parent_frame, child_frame;
};

// geometry_msgs/PoseStamped, geometry_msgs/PoseWithCovarianceStamped, nav_msgs/Odometry (the pose
// of child_frame_id in header.frame_id) or tf: poses at their header stamps, sorted by stamp; a
// repeated stamp keeps the last message and adds a warning.
Trajectory read_bag_trajectory(const std::string& bag_path, const BagPoseTopic& pose);

// std_msgs/Float64 at the bag's receive time, or a stamped message whose definition starts with
// `Header header` then `float64 NAME` at its header stamp; the phase in cycles (any finite real,
// its fraction used), unwrapped the short way round as a phase log's rows are. At least two.
PhaseLog read_bag_phase_log(const std::string& bag_path, const std::string& topic);

// sensor_msgs/JointState: one row per message at its header stamp (sorted; a repeated stamp keeps
// the later message), the joints named and ordered as in the first message (later messages are
// mapped by name), positions in radians. line_of_row holds each row's message index (in receive
// order); the rules of io::check_joint_log apply, naming "message K".
JointLog read_bag_joint_log(const std::string& bag_path, const std::string& topic);

// A std_msgs/String topic (a URDF on /robot_description): its last message's text.
std::string read_bag_string(const std::string& bag_path, const std::string& topic);

}  // namespace gaittrust::bag
