#pragma once
// ROS 2 messages in CDR (formats.md "MCAP"), as ROS 2 bags store them: a 4-byte encapsulation
// header (00 00 big endian, 00 01 little endian; XCDR1), then the fields, each primitive aligned
// to its size (8 at most) counted from the end of that header; a string is a uint32 length with
// its NUL, a sequence a uint32 count and its elements (aligned only when there are any). The
// types the bag readers take, and the check of the `ros2msg` schema text a file carries against
// the layout decoded here.
#include <cstdint>
#include <gaittrust/io/bag_topic_rows.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace gaittrust::io {

enum class Ros2Type { joint_state, pose_stamped, odometry, tf_message, string };

// "sensor_msgs/msg/JointState", "geometry_msgs/msg/PoseStamped", "nav_msgs/msg/Odometry",
// "tf2_msgs/msg/TFMessage", "std_msgs/msg/String" (also without "/msg"); false for others.
bool ros2_type_of(std::string_view schema_name, Ros2Type& type);
inline constexpr const char* kRos2Types =
    "sensor_msgs/msg/JointState, geometry_msgs/msg/PoseStamped, nav_msgs/msg/Odometry, "
    "tf2_msgs/msg/TFMessage or std_msgs/msg/String";

// Empty when the schema text (ros2msg: the type's fields, then each field type's as
// "MSG: pkg/Type" sections) declares the fields decoded here, in order, with these types (package
// prefixes aside; comments, constants and default values skipped); else what differs.
std::string ros2_schema_mismatch(Ros2Type type, std::string_view schema_text);

// Bytes that do not hold the type: too few, an unknown encapsulation, a string without its NUL,
// or more than 3 bytes of padding after the last field.
struct CdrError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

JointStateMessage decode_ros2_joint_state(std::string_view data);
// One pose (TFMessage: each transform), the frames without a leading '/'.
std::vector<FramedPose> decode_ros2_poses(Ros2Type type, std::string_view data);
std::string decode_ros2_string(std::string_view data);

}  // namespace gaittrust::io
