// Any bytes: the MCAP reader (records, chunks in each compression, CRCs), the CDR decoders of
// every ROS 2 type it takes and the rows made of them (a joint log, a trajectory) return a value
// or throw InputError / CdrError, never crash, hang or allocate what the bytes merely claim.
#include <cstdint>
#include <gaittrust/error.hpp>
#include <gaittrust/io/bag_topic_rows.hpp>
#include <gaittrust/io/mcap_file.hpp>
#include <gaittrust/io/ros2_messages.hpp>
#include <string_view>

namespace {

using namespace gaittrust::io;

// Every message of the topic decoded as its type, then made into rows.
void decode_all(const McapTopic& t, Ros2Type type) {
  std::vector<std::pair<JointStateMessage, std::size_t>> states;
  std::vector<std::pair<std::vector<FramedPose>, std::string>> poses;
  for (std::size_t k = 0; k < t.messages.size(); ++k) {
    try {
      if (type == Ros2Type::joint_state) {
        states.emplace_back(decode_ros2_joint_state(t.messages[k].data), k);
      } else if (type == Ros2Type::string) {
        (void)decode_ros2_string(t.messages[k].data);
      } else {
        poses.emplace_back(decode_ros2_poses(type, t.messages[k].data), t.messages[k].where);
      }
    } catch (const CdrError&) {
    }
  }
  try {
    if (!states.empty()) {
      (void)joint_log_of_states("fuzz", std::move(states));
    }
    if (!poses.empty()) {
      const bool tf = type == Ros2Type::tf_message;
      (void)trajectory_of_poses("fuzz", "topic", poses, tf, tf ? "map" : "", tf ? "base" : "");
    }
  } catch (const gaittrust::InputError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  for (const char* topic : {"/joint_states", "/tf", "/odom", "/robot_description"}) {
    try {
      const McapTopic t = parse_mcap_topic(bytes, "fuzz", topic);
      Ros2Type type{};
      if (ros2_type_of(t.schema_name, type)) {
        (void)ros2_schema_mismatch(type, t.schema_text);
        decode_all(t, type);
      }
    } catch (const gaittrust::InputError&) {
    }
  }
  return 0;
}
