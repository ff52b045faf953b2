// Any bytes: the MCAP reader (records, chunks in each compression, CRCs) and the CDR decoders of
// every ROS 2 type it takes return a value or throw InputError / CdrError, never crash, hang or
// allocate what the bytes merely claim.
#include <cstdint>
#include <gaittrust/error.hpp>
#include <gaittrust/io/mcap_file.hpp>
#include <gaittrust/io/ros2_messages.hpp>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace gaittrust::io;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  for (const char* topic : {"/joint_states", "/tf", "/odom", "/robot_description"}) {
    try {
      const McapTopic t = parse_mcap_topic(bytes, "fuzz", topic);
      Ros2Type type{};
      if (!ros2_type_of(t.schema_name, type)) {
        continue;
      }
      (void)ros2_schema_mismatch(type, t.schema_text);
      for (const McapMessage& m : t.messages) {
        try {
          if (type == Ros2Type::joint_state) {
            (void)decode_ros2_joint_state(m.data);
          } else if (type == Ros2Type::string) {
            (void)decode_ros2_string(m.data);
          } else {
            (void)decode_ros2_poses(type, m.data);
          }
        } catch (const CdrError&) {
        }
      }
    } catch (const gaittrust::InputError&) {
    }
  }
  return 0;
}
