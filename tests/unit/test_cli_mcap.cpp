// `--bag` with an MCAP file (a ROS 2 bag, told from a ROS 1 bag by its magic bytes) on curve,
// replay, ate and rpe: the files of tests/data/mcap give what the text files they were written
// from give, byte for byte; bad MCAP input exits 2 naming the file, nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../support/run_program.hpp"
#include "../support/shared_helpers.hpp"

using test_support::run;
using test_support::scratch;
using test_support::slurp;

using test_support::contains;

namespace {

std::string quoted_data(const std::string& name) {
  std::string quoted = "'";  // appended piecewise: GCC 12 warns (-Wrestrict) on "'" + string
  quoted += GAITTRUST_SOURCE_DIR;
  quoted += "/tests/data/" + name + "'";
  return quoted;
}
const std::string kSnakeArg = quoted_data("mcap/ros2_lab_snake.mcap");
const std::string kFr1Arg = quoted_data("mcap/ros2_fr1_xyz.mcap");
const std::string kUrdfArg = quoted_data("robots/lab_snake.urdf");

}  // namespace

TEST(CliMcap, JointStatesGiveTheCsvLogsCurveAndTheBagsUrdfTheFilesOne) {
  const auto csv =
      run("curve --joint-log " + quoted_data("robots/lab_snake_states_sidewinding.csv") +
          " --robot " + kUrdfArg);
  const auto bag =
      run("curve --bag " + kSnakeArg + " --joint-topic /joint_states --robot " + kUrdfArg);
  const auto topic = run("curve --bag " + kSnakeArg +
                         " --joint-topic joint_states --robot-topic /robot_description");
  ASSERT_EQ(csv.code, 0) << csv.err;
  ASSERT_EQ(bag.code, 0) << bag.err;
  ASSERT_EQ(topic.code, 0) << topic.err;
  EXPECT_GT(csv.out.size(), 1000u);
  EXPECT_EQ(bag.out, csv.out);
  EXPECT_EQ(topic.out, csv.out);
  EXPECT_TRUE(contains(bag.err, "messages 348 to 1277")) << bag.err;
  // A rosbag2 folder with the file in it reads as the file.
  const auto folder = scratch() / "rosbag2_snake";
  std::filesystem::create_directories(folder);
  std::filesystem::copy_file(
      std::string(GAITTRUST_SOURCE_DIR) + "/tests/data/mcap/ros2_lab_snake.mcap",
      folder / "rosbag2_snake_0.mcap", std::filesystem::copy_options::overwrite_existing);
  const auto in_folder =
      run("curve --bag '" + folder.string() + "' --joint-topic /joint_states --robot " + kUrdfArg);
  ASSERT_EQ(in_folder.code, 0) << in_folder.err;
  EXPECT_EQ(in_folder.out, csv.out);
}

TEST(CliMcap, AteRpeAndReplayTakeMcapAsTheyTakeTextFiles) {
  const std::string est = quoted_data("freiburg1_xyz-rgbdslam.txt");
  const std::string gt = quoted_data("freiburg1_xyz-groundtruth.txt");
  const auto text = run("ate --estimate " + est + " --groundtruth " + gt);
  const auto bag =
      run("ate --bag " + kFr1Arg + " --pose-topic /est/pose --groundtruth-topic /groundtruth");
  ASSERT_EQ(text.code, 0) << text.err;
  ASSERT_EQ(bag.code, 0) << bag.err;
  EXPECT_EQ(bag.out, text.out);
  EXPECT_TRUE(contains(bag.out, "\"rmse_m\":0.01347346")) << bag.out;
  const auto rpe_text = run("rpe --estimate " + est + " --groundtruth " + gt);
  const auto rpe_tf =
      run("rpe --bag " + kFr1Arg + " --pose-topic /tf --frames world camera --groundtruth " + gt);
  ASSERT_EQ(rpe_tf.code, 0) << rpe_tf.err;
  EXPECT_EQ(rpe_tf.out, rpe_text.out);
  const std::string trust = (scratch() / "mcap.trust.json").string();
  ASSERT_EQ(run("trust --preset lateral_undulation --threshold-deg 15 --out '" + trust + "'").code,
            0);
  const std::string a = (scratch() / "mcap_text.tum").string();
  const std::string b = (scratch() / "mcap_bag.tum").string();
  const std::string rest = " --phase-log " + quoted_data("freiburg1_xyz-phase.csv") + " --trust '" +
                           trust + "' --no-optimize --filtered-out ";
  ASSERT_EQ(run("replay --trajectory " + est + rest + "'" + a + "'").code, 0);
  const auto replay =
      run("replay --bag " + kFr1Arg + " --pose-topic /est/pose" + rest + "'" + b + "'");
  ASSERT_EQ(replay.code, 0) << replay.err;
  EXPECT_GT(slurp(a).size(), 1000u);
  EXPECT_EQ(slurp(b), slurp(a));
}

TEST(CliMcap, BadMcapInputExitsTwoNamingWhatIsWrong) {
  const std::string out = (scratch() / "mcap_never.csv").string();
  const std::string cut = (scratch() / "cut.mcap").string();
  {
    const std::string whole =
        slurp(std::string(GAITTRUST_SOURCE_DIR) + "/tests/data/mcap/ros2_lab_snake.mcap");
    std::ofstream(cut, std::ios::binary) << whole.substr(0, whole.size() / 2);
  }
  struct Case {
    std::string args, says;
  };
  for (const Case& c : {
           Case{"curve --bag " + quoted_data("mcap/ros2_schema_mismatch.mcap") +
                    " --joint-topic /joint_states",
                "topic /joint_states: expected the schema of sensor_msgs/msg/JointState"},
           Case{"curve --bag '" + cut + "' --joint-topic /joint_states", "(Chunk record)"},
           Case{"curve --bag " + kSnakeArg + " --joint-topic /robot_description",
                "expected sensor_msgs/msg/JointState, got std_msgs/msg/String"},
           Case{"curve --bag " + kSnakeArg + " --joint-topic /nope", "/joint_states (sensor_msgs"},
           Case{"curve --bag " + kSnakeArg +
                    " --joint-topic /joint_states --robot-topic /joint_states",
                "expected std_msgs/msg/String"},
           Case{"curve --bag " + kSnakeArg + " --joint-topic /joint_states --robot " + kUrdfArg +
                    " --robot-topic /robot_description",
                "--robot-topic or --robot"},
           Case{
               "replay --bag " + kFr1Arg + " --pose-topic /est/pose --phase-topic /phase --trust x",
               "phase topics are not read from MCAP"},
           Case{"ate --bag " + kFr1Arg + " --pose-topic /tf --groundtruth-topic /groundtruth",
                "expected --frames PARENT CHILD"},
       }) {
    const auto r = run(c.args + (c.args.rfind("curve", 0) == 0 ? " --out '" + out + "'" : ""));
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_TRUE(contains(r.err, c.says)) << c.args << "\n" << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.args;
  }
}
