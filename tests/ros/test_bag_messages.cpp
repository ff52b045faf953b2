// The bag's message decoding rules without a bag (Debian's python3-rosbag, which writes the bags of
// test_bag_input.py, is not always there): a message is read whole, and the type messages say
// what differs.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "bag_messages.hpp"

namespace {

using namespace gaittrust::bag::detail;

// ROS 1 serialisation: little-endian numbers, strings as a uint32 length and their bytes.
struct Bytes {
  std::vector<std::uint8_t> data;
  void u32(std::uint32_t v) { raw(&v, sizeof v); }
  void f64(double v) { raw(&v, sizeof v); }
  void str(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    raw(s.data(), s.size());
  }
  void raw(const void* p, std::size_t n) {
    const auto* b = static_cast<const std::uint8_t*>(p);
    for (std::size_t i = 0; i < n; ++i) data.push_back(b[i]);
  }
  void header(const std::string& frame) {
    u32(7);  // seq
    u32(12);
    u32(500000000);
    str(frame);
  }
  void pose() {
    for (const double v : {1.0, 2.0, 3.0, 0.0, 0.0, 0.0, 1.0}) f64(v);
  }
  void doubles(int n) {
    for (int i = 0; i < n; ++i) f64(0.0);
  }
};

Bytes message_of(PoseType type) {
  Bytes b;
  if (type == PoseType::tf) {
    b.u32(1);
    b.header("/map");
    b.str("cam");
    b.pose();
    return b;
  }
  b.header("/map");
  if (type == PoseType::odometry) b.str("base");
  b.pose();
  if (type != PoseType::pose_stamped) b.doubles(36);  // pose covariance
  if (type == PoseType::odometry) b.doubles(6 + 36);  // twist and its covariance
  return b;
}

TEST(BagMessages, EachPoseTypeIsReadWholeAndNotOneByteMore) {
  for (const PoseType type : {PoseType::pose_stamped, PoseType::pose_with_covariance_stamped,
                              PoseType::odometry, PoseType::tf}) {
    Bytes b = message_of(type);
    const auto poses = decode_poses(type, b.data.data(), b.data.size());
    ASSERT_EQ(poses.size(), 1u);
    EXPECT_EQ(poses[0].parent_frame, "map");
    EXPECT_DOUBLE_EQ(poses[0].pose.timestamp_s, 12.5);
    EXPECT_DOUBLE_EQ(poses[0].pose.position.y(), 2.0);
    for (const std::size_t extra : {1u, 8u, 16u}) {
      Bytes longer = b;
      longer.data.resize(b.data.size() + extra, 0);
      try {
        decode_poses(type, longer.data.data(), longer.data.size());
        ADD_FAILURE() << "a message with " << extra << " trailing bytes was accepted";
      } catch (const MessageTooShort& e) {
        EXPECT_NE(std::string(e.what()).find(std::to_string(extra) + " more"), std::string::npos)
            << e.what();
      }
    }
    EXPECT_THROW(decode_poses(type, b.data.data(), b.data.size() - 1), MessageTooShort);
  }
}

TEST(BagMessages, PhaseMessagesAreReadWhole) {
  Bytes plain;
  plain.f64(0.25);
  EXPECT_EQ(decode_float64(plain.data.data(), plain.data.size()), 0.25);
  plain.doubles(2);
  EXPECT_THROW(decode_float64(plain.data.data(), plain.data.size()), MessageTooShort);
  Bytes stamped;
  stamped.header("");
  stamped.f64(0.5);
  EXPECT_EQ(decode_stamped_float64(stamped.data.data(), stamped.data.size()).second, 0.5);
  stamped.doubles(2);
  EXPECT_THROW(decode_stamped_float64(stamped.data.data(), stamped.data.size()), MessageTooShort);
}

TEST(BagMessages, TwoDefinitionsOfOneTypeAreToldApartByTheirMd5) {
  const std::string same =
      one_type_expected("geometry_msgs/PoseStamped", "aaaa", "geometry_msgs/PoseStamped", "bbbb");
  EXPECT_EQ(same,
            "expected one message type on the topic, got geometry_msgs/PoseStamped with two "
            "definitions (md5 aaaa and bbbb)");
  EXPECT_EQ(one_type_expected("geometry_msgs/PoseStamped", "aaaa", "nav_msgs/Odometry", "cccc"),
            "expected one message type on the topic, got geometry_msgs/PoseStamped and "
            "nav_msgs/Odometry");
}

// sensor_msgs/JointState: header, string[] name, float64[] position, velocity, effort.
Bytes joint_state(std::uint32_t names, std::uint32_t positions) {
  Bytes b;
  b.header("");
  b.u32(names);
  for (std::uint32_t i = 0; i < names && i < 3; ++i)
    b.str(std::string{'j', static_cast<char>('0' + i)});
  b.u32(positions);
  for (std::uint32_t i = 0; i < positions && i < 3; ++i) b.f64(0.5 * i);
  b.u32(0);  // velocity
  b.u32(0);  // effort
  return b;
}

TEST(BagMessages, StringDecodesWhole) {
  Bytes b;
  b.str("<robot/>");
  EXPECT_EQ(decode_string(b.data.data(), b.data.size()), "<robot/>");
  EXPECT_THROW(decode_string(b.data.data(), b.data.size() - 1), MessageTooShort);
  b.u32(0);
  EXPECT_THROW(decode_string(b.data.data(), b.data.size()), MessageTooShort);
  EXPECT_TRUE(is_string("std_msgs/String", "992ce8a1687cec8c8bd883ec73ca41d1"));
}

TEST(BagMessages, JointStateDecodesNamesPositionsAndStamp) {
  const Bytes b = joint_state(3, 3);
  const JointStateMessage m = decode_joint_state(b.data.data(), b.data.size());
  EXPECT_EQ(m.stamp_s, 12.5);
  EXPECT_EQ(m.names, (std::vector<std::string>{"j0", "j1", "j2"}));
  EXPECT_EQ(m.position_rad, (std::vector<double>{0.0, 0.5, 1.0}));
  EXPECT_TRUE(is_joint_state("sensor_msgs/JointState", "3066dcd76a6cfaef579bd0f34173e9fd"));
  EXPECT_FALSE(is_joint_state("sensor_msgs/JointState", "0066dcd76a6cfaef579bd0f34173e9fd"));
}

TEST(BagMessages, JointStateLengthsPastTheEndThrowBeforeAllocating) {
  // 4e9 names or positions in a message of 70 bytes: refused, not reserved.
  for (const auto& b : {joint_state(0xffffffffu, 3), joint_state(3, 0xffffffffu)}) {
    EXPECT_THROW(decode_joint_state(b.data.data(), b.data.size()), MessageTooShort);
  }
  Bytes longer = joint_state(3, 3);
  longer.u32(0);
  EXPECT_THROW(decode_joint_state(longer.data.data(), longer.data.size()), MessageTooShort);
  for (std::size_t cut = 0; cut < joint_state(3, 3).data.size(); ++cut) {
    const Bytes whole = joint_state(3, 3);
    EXPECT_THROW(decode_joint_state(whole.data.data(), cut), MessageTooShort) << cut;
  }
}

}  // namespace
