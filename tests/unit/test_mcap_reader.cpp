// The MCAP reader (ROS 2 bags, formats.md "MCAP") on the files tests/data/mcap/make_mcap_files.py
// writes from the specification: every message type round trips to the values written, through
// each chunk compression and big-endian CDR; the lab snake's joint states equal its CSV log; a
// schema that does not match and the hostile cases (a 4 GiB length, a cut file, a wrong CRC)
// are InputErrors naming the file, the byte offset and the record.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <gaittrust/error.hpp>
#include <gaittrust/io/joint_log_file.hpp>
#include <gaittrust/io/mcap_file.hpp>
#include <gaittrust/io/mcap_topics.hpp>
#include <gaittrust/io/ros2_messages.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <gaittrust/text/text_file.hpp>
#include <string>
#include <vector>

#include "../support/scratch_files.hpp"
#include "../support/shared_helpers.hpp"

using namespace gaittrust;

using test_support::contains;

namespace {

std::string data_file(const std::string& name) {
  return std::string(GAITTRUST_SOURCE_DIR) + "/tests/data/" + name;
}
const std::string kSmall = data_file("mcap/ros2_small_be.mcap");
const std::string kLabSnakeMcap = data_file("mcap/ros2_lab_snake.mcap");
const std::string kFr1Mcap = data_file("mcap/ros2_fr1_xyz.mcap");

std::string bytes_of(const std::string& path) {
  return io::read_binary_file(path, std::size_t{64} << 20);
}

// The top-level records: {offset, opcode}.
std::vector<std::pair<std::size_t, int>> records(const std::string& b) {
  std::vector<std::pair<std::size_t, int>> out;
  std::size_t off = 8;
  while (off + 9 <= b.size() - 8) {
    std::uint64_t len = 0;
    std::memcpy(&len, b.data() + off + 1, 8);
    out.emplace_back(off, static_cast<unsigned char>(b[off]));
    off += 9 + len;
  }
  return out;
}

std::size_t first_record(const std::string& b, int op) {
  for (const auto& [off, o] : records(b)) {
    if (o == op) {
      return off;
    }
  }
  ADD_FAILURE() << "no record of opcode " << op;
  return 0;
}

// The InputError message of parsing `bytes` for `topic`, or "" when it parsed.
std::string error_of(const std::string& bytes, const std::string& topic = "/joint_states") {
  try {
    io::parse_mcap_topic(bytes, "hostile.mcap", topic);
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST(McapReader, BigEndianJointStatesRoundTrip) {
  const JointLog log = io::read_mcap_joint_log(kSmall, "/joint_states");
  ASSERT_EQ(log.rows(), 3u);
  EXPECT_EQ(log.joint_names, (std::vector<std::string>{"a", "bb", "ccc"}));
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(log.time_s[k], 10.0 + static_cast<double>(k) + 0.25);
    EXPECT_EQ(log.row(k)[0], 0.5 * static_cast<double>(k));
    EXPECT_EQ(log.row(k)[1], -0.25);
    EXPECT_EQ(log.row(k)[2], 1.0 + static_cast<double>(k));
  }
}

TEST(McapReader, PosesOdometryTfAndStringsRoundTrip) {
  const Trajectory pose = io::read_mcap_trajectory(kSmall, "pose", "", "");
  ASSERT_EQ(pose.poses.size(), 2u);
  EXPECT_EQ(pose.poses[0].timestamp_s, 20.0 + 5e-9);
  EXPECT_EQ(pose.poses[0].position, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(pose.poses[0].orientation.w(), 1.0);  // (0, 0, 0, 2) normalised
  EXPECT_EQ(pose.poses[1].orientation.z(), 1.0);
  const Trajectory odom = io::read_mcap_trajectory(kSmall, "/odom", "", "");
  ASSERT_EQ(odom.poses.size(), 2u);
  EXPECT_EQ(odom.poses[1].position.x(), 2.0);
  EXPECT_EQ(odom.poses[1].timestamp_s, 31.0);
  const Trajectory tf = io::read_mcap_trajectory(kSmall, "/tf", "/odom", "base");
  ASSERT_EQ(tf.poses.size(), 1u);
  EXPECT_EQ(tf.poses[0].position.x(), 3.0);
  EXPECT_EQ(io::read_mcap_trajectory(kSmall, "/tf", "map", "odom").poses[0].position.z(), 9.0);
  EXPECT_EQ(io::read_mcap_string(kSmall, "/text"), "<robot name=\"x\"/>");
  EXPECT_THROW(io::read_mcap_trajectory(kSmall, "/tf", "map", "base"), InputError);
  EXPECT_THROW(io::read_mcap_trajectory(kSmall, "/tf", "", ""), InputError);
  EXPECT_THROW(io::read_mcap_trajectory(kSmall, "/joint_states", "", ""), InputError);
}

// zstd chunks: the same joint angles as the lab snake's CSV log, in the URDF's joint order.
TEST(McapReader, ZstdJointStatesEqualTheCsvLog) {
  const JointLog bag = io::select_joints_by_name(
      io::read_mcap_joint_log(kLabSnakeMcap, "/joint_states"),
      {"joint_1", "joint_2", "joint_3", "joint_4", "joint_5", "joint_6", "joint_7", "joint_8",
       "joint_9", "joint_10", "joint_11", "joint_12"},
      "test");
  io::JointLogColumns columns;
  const JointLog csv =
      io::read_joint_log(data_file("robots/lab_snake_states_sidewinding.csv"), columns);
  ASSERT_EQ(bag.rows(), csv.rows());
  ASSERT_EQ(bag.joints, csv.joints);
  EXPECT_EQ(bag.angles_rad, csv.angles_rad);
  for (std::size_t k = 0; k < csv.rows(); ++k) {
    ASSERT_NEAR(bag.time_s[k], csv.time_s[k], 1e-6) << k;  // ns stamps against decimal text
  }
  EXPECT_TRUE(contains(io::read_mcap_string(kLabSnakeMcap, "/robot_description"), "<robot"));
}

// lz4 chunks: the RGBDSLAM estimate as written from its TUM file.
TEST(McapReader, Lz4PosesEqualTheTumFile) {
  const Trajectory tum = io::read_trajectory_file(data_file("freiburg1_xyz-rgbdslam.txt"));
  for (const auto& [topic, parent, child] :
       {std::tuple{"/est/pose", "", ""}, std::tuple{"/tf", "world", "camera"}}) {
    const Trajectory bag = io::read_mcap_trajectory(kFr1Mcap, topic, parent, child);
    ASSERT_EQ(bag.poses.size(), tum.poses.size()) << topic;
    for (std::size_t k = 0; k < tum.poses.size(); ++k) {
      ASSERT_EQ(bag.poses[k].position, tum.poses[k].position) << topic << k;
      ASSERT_NEAR(bag.poses[k].timestamp_s, tum.poses[k].timestamp_s, 1e-6);
      ASSERT_LT(bag.poses[k].orientation.angularDistance(tum.poses[k].orientation), 1e-12);
    }
  }
  EXPECT_EQ(io::read_mcap_trajectory(kFr1Mcap, "/groundtruth", "", "").poses.size(), 3000u);
}

TEST(McapReader, SchemaThatDoesNotMatchNamesTheTopic) {
  try {
    io::read_mcap_joint_log(data_file("mcap/ros2_schema_mismatch.mcap"), "/joint_states");
    FAIL() << "a float32[] position was taken";
  } catch (const InputError& e) {
    EXPECT_TRUE(contains(e.what(), "topic /joint_states")) << e.what();
    EXPECT_TRUE(contains(e.what(), "float32[] position")) << e.what();
  }
  // The layouts decoded here, against schema texts.
  EXPECT_EQ(io::ros2_schema_mismatch(io::Ros2Type::string, "string data\n"), "");
  EXPECT_NE(io::ros2_schema_mismatch(io::Ros2Type::string, "string text\n"), "");
  EXPECT_NE(io::ros2_schema_mismatch(io::Ros2Type::pose_stamped, "std_msgs/Header header\n"), "");
}

TEST(McapReader, FourGibLengthsAreRefusedNamingOffsetAndRecord) {
  const std::string good = bytes_of(kLabSnakeMcap);
  for (const int op : {0x03, 0x04, 0x06, 0x07}) {
    std::string b = good;
    const std::size_t at = first_record(b, op);
    const std::uint64_t huge = std::uint64_t{4} << 30;
    std::memcpy(b.data() + at + 1, &huge, 8);
    const std::string e = error_of(b);
    EXPECT_TRUE(contains(e, "hostile.mcap: byte " + std::to_string(at) + " (")) << e;
    EXPECT_TRUE(contains(e, "4294967296 bytes")) << e;
  }
  // A chunk whose uncompressed_size says 4 GiB: refused before the buffer is made.
  std::string b = good;
  const std::size_t chunk = first_record(b, 0x06);
  const std::uint64_t huge = std::uint64_t{4} << 30;
  std::memcpy(b.data() + chunk + 9 + 16, &huge, 8);
  const std::string e = error_of(b);
  EXPECT_TRUE(contains(e, "byte " + std::to_string(chunk) + " (Chunk record)")) << e;
  EXPECT_TRUE(contains(e, "uncompressed_size at most")) << e;
}

TEST(McapReader, WrongCrcsAreRefused) {
  // A byte of a chunk's compressed records: lz4 or the CRC says so; of an uncompressed chunk's:
  // the CRC.
  const std::string small = bytes_of(kSmall);
  std::string b = small;
  const std::size_t chunk = first_record(b, 0x06);
  b[b.size() - 8 - 29 + 9 + 8] ^= 0x01;  // the Footer's summary_offset_start: the summary's CRC
  EXPECT_TRUE(contains(error_of(b), "summary_crc")) << error_of(b);
  b = small;
  b[chunk + 200] ^= 0x01;
  EXPECT_TRUE(contains(error_of(b), "uncompressed_crc")) << error_of(b);
  b = small;
  b[first_record(b, 0x05) + 40] ^= 0x01;  // a top-level message: the data section's CRC
  EXPECT_TRUE(contains(error_of(b), "data_section_crc")) << error_of(b);
  EXPECT_TRUE(contains(error_of(b), "(Data End record)")) << error_of(b);
}

TEST(McapReader, EveryCutFileIsAnInputError) {
  for (const std::string& path : {kSmall, data_file("mcap/ros2_schema_mismatch.mcap")}) {
    const std::string good = bytes_of(path);
    EXPECT_EQ(error_of(good), "");
    for (std::size_t n = 0; n < good.size(); ++n) {
      ASSERT_NE(error_of(good.substr(0, n)), "") << path << " cut at " << n;
    }
  }
  const std::string snake = bytes_of(kLabSnakeMcap);
  const std::size_t chunk = first_record(snake, 0x06);
  const std::string e = error_of(snake.substr(0, chunk + 500));
  EXPECT_TRUE(contains(e, "byte " + std::to_string(chunk) + " (Chunk record)")) << e;
  EXPECT_EQ(error_of("not an mcap file"),
            "hostile.mcap: byte 0: expected the MCAP magic "
            "\\x89MCAP0\\r\\n");
}

TEST(McapReader, CdrLengthsPastTheEndThrow) {
  // JointState, little endian: stamp, frame_id "", then a name count of 0xffffffff.
  std::string m("\x00\x01\x00\x00", 4);
  m += std::string("\x01\x00\x00\x00\x00\x00\x00\x00\x01\x00\x00\x00\x00\x00\x00\x00", 16);
  m += std::string("\xff\xff\xff\xff", 4);
  EXPECT_THROW(io::decode_ros2_joint_state(m), io::CdrError);
  EXPECT_THROW(io::decode_ros2_string(std::string("\x00\x01\x00\x00\xff\xff\xff\x7f", 8)),
               io::CdrError);
  EXPECT_THROW(io::decode_ros2_string(std::string("\x00\x07\x00\x00", 4)), io::CdrError);
  EXPECT_EQ(io::decode_ros2_string(std::string("\x00\x00\x00\x00\x00\x00\x00\x03hi\x00", 11)),
            "hi");  // big endian
}

TEST(McapReader, TellsMcapFromRos1BagsByContent) {
  EXPECT_TRUE(io::is_mcap_file(kSmall));
  EXPECT_FALSE(io::is_mcap_file(data_file("freiburg1_xyz-rgbdslam.txt")));
  EXPECT_FALSE(io::is_mcap_file("/nonexistent.mcap"));
  EXPECT_TRUE(io::is_mcap("\x89MCAP0\r\n"));
  EXPECT_FALSE(io::is_mcap("#ROSBAG V2.0\n"));
  EXPECT_EQ(io::mcap_crc32("123456789"), 0xCBF43926u);  // the CRC-32 check value
}

// A 3 MiB attachment among the records is read past in blocks, its bytes still in the data
// section's CRC; the file is read from disk a record at a time.
TEST(McapReader, LargeRecordsAreReadPastAndStillSummed) {
  std::string b = bytes_of(kSmall);
  const std::size_t header_end = [&] {
    std::uint64_t len = 0;
    std::memcpy(&len, b.data() + 9, 8);
    return static_cast<std::size_t>(8 + 9 + len);
  }();
  std::string attachment(1, '\x09');
  const std::uint64_t len = std::uint64_t{3} << 20;
  attachment.append(reinterpret_cast<const char*>(&len), 8);
  attachment.append(static_cast<std::size_t>(len), 'x');
  b.insert(header_end, attachment);
  const std::size_t data_end = first_record(b, 0x0F);
  const std::uint32_t crc = io::mcap_crc32(std::string_view(b).substr(0, data_end));
  std::memcpy(b.data() + data_end + 9, &crc, 4);
  std::memset(b.data() + b.size() - 8 - 4, 0, 4);  // the summary moved: its CRC not given
  const std::string path = (test_support::scratch() / "large.mcap").string();
  std::ofstream(path, std::ios::binary) << b;
  EXPECT_EQ(io::read_mcap_joint_log(path, "/joint_states").rows(), 3u);
  b[header_end + 9 + 1000] ^= 0x01;  // a byte of the attachment: the data section's CRC says so
  std::ofstream(path, std::ios::binary) << b;
  try {
    io::read_mcap_joint_log(path, "/joint_states");
    ADD_FAILURE() << "a changed attachment byte passed the data section's CRC";
  } catch (const InputError& e) {
    EXPECT_TRUE(contains(e.what(), "data_section_crc")) << e.what();
  }
  std::filesystem::remove(path);
  EXPECT_THROW(io::read_mcap_topic("/dev/null", "/x"), InputError);  // not a regular file
}

// `ros2 bag record -o run` writes a folder: run/metadata.yaml and run/run_0.mcap.
TEST(McapReader, ARosbag2FolderNamesItsOneMcapFile) {
  const auto folder = test_support::scratch() / "rosbag2_run";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  EXPECT_THROW(io::mcap_file_of_folder(folder.string()), InputError);  // no .mcap file
  std::ofstream(folder / "metadata.yaml") << "rosbag2_bagfile_information:\n";
  std::filesystem::copy_file(kSmall, folder / "run_0.mcap");
  EXPECT_EQ(io::mcap_file_of_folder(folder.string()), (folder / "run_0.mcap").string());
  EXPECT_EQ(io::mcap_file_of_folder(kSmall), kSmall);  // a file is itself
  std::filesystem::copy_file(kSmall, folder / "run_1.mcap");
  try {
    io::mcap_file_of_folder(folder.string());
    ADD_FAILURE() << "a split bag was taken";
  } catch (const InputError& e) {
    EXPECT_TRUE(contains(e.what(), "run_1.mcap")) << e.what();
  }
  std::filesystem::remove_all(folder);
}

// Far better than 1000:1 (a chunk of black images): within the 64 MiB floor, read.
TEST(McapReader, HighlyCompressibleChunksAreRead) {
  const std::string path = data_file("mcap/ros2_compressible_zstd.mcap");
  EXPECT_LT(bytes_of(path).size(), 4096u);
  EXPECT_EQ(io::read_mcap_string(path, "/robot_description"), std::string(4 << 20, 'a'));
}
