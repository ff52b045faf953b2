#pragma once
// ROS 1 messages decoded from their serialised bytes (internal): little-endian, strings and arrays
// as a uint32 length and their elements, a Header as seq, stamp (sec, nsec), frame_id. Only the
// types the bag readers take; each decoder throws MessageTooShort when the bytes end early
// (or go on past the message's last field).
#include <cstddef>
#include <cstdint>
#include <gaittrust/io/bag_topic_rows.hpp>
#include <gaittrust/slam/trajectory.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace gaittrust::bag::detail {

struct MessageTooShort : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class PoseType { pose_stamped, pose_with_covariance_stamped, odometry, tf };

// The type by name and md5 sum (tf/tfMessage and tf2_msgs/TFMessage share a layout); false for
// any other, with the list of what is taken in `expected`.
bool pose_type_of(std::string_view datatype, std::string_view md5sum, PoseType& type);
inline constexpr const char* kPoseTypes =
    "geometry_msgs/PoseStamped, geometry_msgs/PoseWithCovarianceStamped, nav_msgs/Odometry or "
    "tf2_msgs/TFMessage";

// Leading '/' removed; child empty for PoseStamped; at the header stamp, quaternion as stored.
using FramedPose = io::FramedPose;

// What a topic with two connections of different types, or of one type with two definitions,
// expected: names both types, or the type and both md5 sums.
std::string one_type_expected(std::string_view type_a, std::string_view md5_a,
                              std::string_view type_b, std::string_view md5_b);

// One pose (tf: every transform of the message).
std::vector<FramedPose> decode_poses(PoseType type, const std::uint8_t* data, std::size_t size);

// sensor_msgs/JointState: the header stamp, the names and the positions (velocity and effort
// are read past, to check the message is whole).
using JointStateMessage = io::JointStateMessage;
bool is_joint_state(std::string_view datatype, std::string_view md5sum);
JointStateMessage decode_joint_state(const std::uint8_t* data, std::size_t size);

bool is_string(std::string_view datatype, std::string_view md5sum);  // std_msgs/String
std::string decode_string(const std::uint8_t* data, std::size_t size);

bool is_float64(std::string_view datatype, std::string_view md5sum);
double decode_float64(const std::uint8_t* data, std::size_t size);

// A definition whose first two fields are `Header header` and `float64 NAME` (comments, constants
// and blank lines skipped): a stamped phase.
bool is_stamped_float64(std::string_view definition);
// {header stamp, value}.
std::pair<double, double> decode_stamped_float64(const std::uint8_t* data, std::size_t size);

}  // namespace gaittrust::bag::detail
