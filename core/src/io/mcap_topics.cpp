#include <gaittrust/error.hpp>
#include <gaittrust/io/bag_topic_rows.hpp>
#include <gaittrust/io/mcap_file.hpp>
#include <gaittrust/io/mcap_topics.hpp>
#include <gaittrust/io/ros2_messages.hpp>
#include <initializer_list>

namespace gaittrust::io {

namespace {

// The topic's messages, its CDR encoding, ros2msg schema and type checked: one of `types`, and
// the schema declaring the fields decoded.
McapTopic checked_topic(const std::string& path, const std::string& topic,
                        std::initializer_list<Ros2Type> types, const char* expected_types,
                        Ros2Type& type) {
  McapTopic t = read_mcap_topic(path, topic);
  const std::string where = "topic " + topic;
  bool known = ros2_type_of(t.schema_name, type);
  if (known) {
    known = false;
    for (const Ros2Type k : types) {
      known = known || k == type;
    }
  }
  if (!known) {
    throw InputError(path, where,
                     std::string("expected ") + expected_types + ", got " +
                         (t.schema_name.empty() ? std::string("no schema") : t.schema_name));
  }
  if (t.message_encoding != "cdr" || t.schema_encoding != "ros2msg") {
    throw InputError(path, where,
                     "expected message encoding cdr and schema encoding ros2msg (a ROS 2 bag), "
                     "got " +
                         t.message_encoding + " and " + t.schema_encoding);
  }
  if (const std::string m = ros2_schema_mismatch(type, t.schema_text); !m.empty()) {
    throw InputError(path, where,
                     "expected the schema of " + t.schema_name + " as gaittrust decodes it: " + m);
  }
  return t;
}

[[noreturn]] void bad_message(const std::string& path, const std::string& topic,
                              const McapMessage& m, const McapTopic& t, const CdrError& e) {
  throw InputError(path, "topic " + topic + ", " + m.where,
                   "expected a whole " + t.schema_name + " in CDR: " + e.what());
}

}  // namespace

Trajectory read_mcap_trajectory(const std::string& path, const std::string& topic,
                                const std::string& parent, const std::string& child) {
  Ros2Type type{};
  const McapTopic t =
      checked_topic(path, topic, {Ros2Type::pose_stamped, Ros2Type::odometry, Ros2Type::tf_message},
                    "geometry_msgs/msg/PoseStamped, nav_msgs/msg/Odometry or "
                    "tf2_msgs/msg/TFMessage",
                    type);
  const std::string where = "topic " + topic;
  const bool tf = type == Ros2Type::tf_message;
  if (tf && (parent.empty() || child.empty())) {
    throw InputError(path, where,
                     "expected --frames PARENT CHILD to pick a transform from " + t.schema_name);
  }
  if (!tf && !(parent.empty() && child.empty())) {
    throw InputError(path, where, "expected --frames only with a tf topic, got " + t.schema_name);
  }
  std::vector<std::pair<std::vector<FramedPose>, std::string>> decoded;
  for (const McapMessage& m : t.messages) {
    try {
      decoded.emplace_back(decode_ros2_poses(type, m.data), where + ", " + m.where);
    } catch (const CdrError& e) {
      bad_message(path, topic, m, t, e);
    }
  }
  return trajectory_of_poses(path, where, decoded, tf, without_leading_slash(parent),
                             without_leading_slash(child));
}

JointLog read_mcap_joint_log(const std::string& path, const std::string& topic) {
  Ros2Type type{};
  const McapTopic t =
      checked_topic(path, topic, {Ros2Type::joint_state}, "sensor_msgs/msg/JointState", type);
  std::vector<std::pair<JointStateMessage, std::size_t>> states;
  for (std::size_t k = 0; k < t.messages.size(); ++k) {
    try {
      states.emplace_back(decode_ros2_joint_state(t.messages[k].data), k);
    } catch (const CdrError& e) {
      bad_message(path, topic, t.messages[k], t, e);
    }
  }
  return joint_log_of_states(path + " (topic " + topic + ")", std::move(states));
}

std::string read_mcap_string(const std::string& path, const std::string& topic) {
  Ros2Type type{};
  const McapTopic t = checked_topic(path, topic, {Ros2Type::string}, "std_msgs/msg/String", type);
  try {
    return decode_ros2_string(t.messages.back().data);
  } catch (const CdrError& e) {
    bad_message(path, topic, t.messages.back(), t, e);
  }
}

PhaseLog read_mcap_phase_log(const std::string& path, const std::string& topic) {
  throw InputError(path, "topic " + topic,
                   "expected a ROS 1 bag for --phase-topic: phase topics are not read from MCAP "
                   "files (use --phase-log F, or --gait F --t0 S)");
}

}  // namespace gaittrust::io
