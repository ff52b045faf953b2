// URDF robots (conventions.md section 18): the chain, points, camera and limits read with urdfdom,
// and every bad input an InputError naming the file and the link or joint.
#include <gtest/gtest.h>

#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/io/urdf_robot.hpp>
#include <gaittrust/model/chain_curve.hpp>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/sim/motion_model.hpp>
#include <memory>

#include "../support/shared_helpers.hpp"
#include "urdf_samples.hpp"

using namespace gaittrust;

using test_support::contains;

namespace {

const std::string kLabSnake =
    std::string(GAITTRUST_SOURCE_DIR) + "/tests/data/robots/lab_snake.urdf";

// The InputError's message (fails the test when parsing succeeds).
std::string urdf_error_of(const std::string& xml, const RobotSource& choice = {}) {
  try {
    io::parse_urdf_robot(xml, "robot.urdf", choice);
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "robot.urdf");
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return "";
}

}  // namespace

TEST(UrdfRobot, LabSnakeChainPointsCameraAndLimits) {
  const RobotChain c = io::read_urdf_robot(kLabSnake, {});
  ASSERT_EQ(c.joint_count(), 12);
  EXPECT_EQ(c.joints[0].name, "joint_1");
  EXPECT_EQ(c.joints[11].name, "joint_12");
  EXPECT_EQ(c.frame_names[0], "module_0_in");  // the dummy root has no geometry
  ASSERT_EQ(c.points.size(), 13u);
  // Joint 1 sits 2 x 0.0271 m along the head link's z (two fixed joints composed).
  EXPECT_LT((c.joints[0].origin.translation() - Eigen::Vector3d(0, 0, 0.0542)).norm(), 1e-12);
  EXPECT_EQ(c.camera.frame, 0);
  // Out of the head: -z of the head link.
  EXPECT_LT((c.camera.rotation.col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);
  EXPECT_EQ(c.joints[3].lower_rad, -1.57);
  EXPECT_EQ(c.joints[3].upper_rad, 1.57);
  EXPECT_EQ(c.max_joint_speed_rad_s(), 2.5);
  EXPECT_EQ(c.max_joint_torque_nm(), 2.5);
}

TEST(UrdfRobot, LabSnakeCurveDiffersFromTheBuiltinChain) {
  Gait g = *find_preset("sidewind");
  g.robot.joints = 12;
  const auto robot = std::make_shared<const RobotChain>(io::read_urdf_robot(kLabSnake, {}));
  const DeviationCurve urdf = compute_curve(g, robot, 200);
  const DeviationCurve builtin = compute_curve(g, 200);
  double diff = 0.0;
  for (int i = 0; i < 200; ++i) {
    diff = std::max(diff, std::fabs(urdf.deviation_deg[i] - builtin.deviation_deg[i]));
    EXPECT_TRUE(std::isfinite(urdf.deviation_deg[i]));
  }
  EXPECT_GT(diff, 1.0);
}

TEST(UrdfRobot, BuiltinGeometryGivesTheBuiltinCurveAtTheSamePoints) {
  for (const char* name : {"sidewind", "slither", "rolling", "lateral_undulation"}) {
    const Gait g = *find_preset(name);
    const RobotChain urdf = io::parse_urdf_robot(
        test_support::builtin_geometry_urdf(g.robot.joints, g.robot.module_length_m), "b.urdf", {});
    ASSERT_EQ(urdf.joint_count(), g.robot.joints);
    EXPECT_LT((urdf.camera.rotation.col(2) - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
    // The same chain with the URDF's points: the joint locations.
    RobotChain same = builtin_chain(g.robot);
    for (std::size_t k = 1; k < same.points.size(); ++k) {
      same.points[k].offset_m.setZero();
    }
    const DeviationCurve a = compute_curve(g, std::make_shared<const RobotChain>(urdf), 500);
    const DeviationCurve b = compute_curve(g, std::make_shared<const RobotChain>(same), 500);
    for (int i = 0; i < 500; ++i) {
      ASSERT_NEAR(a.deviation_deg[i], b.deviation_deg[i], 1e-9) << name << " sample " << i;
      ASSERT_NEAR(a.angular_speed_rad_cycle[i], b.angular_speed_rad_cycle[i], 1e-9) << name;
    }
  }
}

TEST(UrdfRobot, ContinuousJointsHaveNoPositionLimits) {
  const RobotChain c =
      io::parse_urdf_robot(test_support::builtin_geometry_urdf(4, 0.1), "b.urdf", {});
  EXPECT_TRUE(std::isinf(c.joints[2].lower_rad));
  EXPECT_EQ(c.joints[1].lower_rad, -1.5);
  EXPECT_EQ(c.max_joint_speed_rad_s(), 3.0);
  EXPECT_EQ(c.max_joint_torque_nm(), 2.0);
}

TEST(UrdfRobot, TreeNeedsATipLink) {
  const std::string tree = test_support::small_urdf(
      "<link name=\"arm\"/><joint name=\"ja\" type=\"revolute\"><parent link=\"m1\"/>"
      "<child link=\"arm\"/><axis xyz=\"0 0 1\"/>"
      "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n");
  const std::string e = urdf_error_of(tree);
  EXPECT_TRUE(contains(e, "link m1")) << e;
  EXPECT_TRUE(contains(e, "--tip-link")) << e;
  RobotSource choice;
  choice.tip_link = "m3";
  EXPECT_EQ(io::parse_urdf_robot(tree, "t.urdf", choice).joint_count(), 3);
  choice.tip_link = "arm";
  EXPECT_EQ(io::parse_urdf_robot(tree, "t.urdf", choice).joint_count(), 2);
}

TEST(UrdfRobot, FixedSideBranchesAndACameraLinkOnThem) {
  // A camera link fixed to the head is a branch without joints: no tip link needed.
  const std::string xml = test_support::small_urdf(
      "<link name=\"cam\"/><joint name=\"jc\" type=\"fixed\"><parent link=\"m0\"/>"
      "<child link=\"cam\"/><origin xyz=\"0 0 0.02\" rpy=\"0 1.5707963267948966 0\"/></joint>\n");
  RobotSource choice;
  choice.camera_link = "cam";
  choice.camera_axis = "+z";
  const RobotChain c = io::parse_urdf_robot(xml, "c.urdf", choice);
  EXPECT_EQ(c.camera.frame, 0);
  // cam's +z is the head's +x (pitched 90 deg about y).
  EXPECT_LT((c.camera.rotation.col(2) - Eigen::Vector3d::UnitX()).norm(), 1e-12);
  choice.camera_link = "nowhere";
  EXPECT_TRUE(contains(urdf_error_of(xml, choice), "camera link nowhere"));
  choice.camera_link = "";
  choice.camera_axis = "sideways";
  EXPECT_TRUE(contains(urdf_error_of(xml, choice), "sideways"));
}

TEST(UrdfRobot, HeadLinkChoosesTheChainsStart) {
  RobotSource choice;
  choice.head_link = "m1";
  const RobotChain c = io::parse_urdf_robot(test_support::small_urdf(), "s.urdf", choice);
  EXPECT_EQ(c.joint_count(), 2);
  EXPECT_EQ(c.frame_names[0], "m1");
  choice.head_link = "m9";
  EXPECT_TRUE(contains(urdf_error_of(test_support::small_urdf(), choice), "head link m9"));
}

TEST(UrdfRobot, PrismaticPlanarFloatingJointsAreErrorsNamingTheJoint) {
  for (const char* type : {"prismatic", "planar", "floating"}) {
    const std::string e = urdf_error_of(test_support::small_urdf("", type));
    EXPECT_TRUE(contains(e, "joint j1")) << e;
    EXPECT_TRUE(contains(e, type)) << e;
  }
}

TEST(UrdfRobot, BadInputIsAnInputErrorNamingTheFile) {
  // Not XML, not a robot, no movable joint, a loop, a missing parent.
  EXPECT_TRUE(contains(urdf_error_of("this is not XML"), "urdfdom"));
  EXPECT_TRUE(contains(urdf_error_of("<robot name=\"r\"><link name=\"a\"/></robot>"), "link a"));
  const std::string loop =
      "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/>"
      "<joint name=\"ab\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>"
      "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>"
      "<joint name=\"ba\" type=\"revolute\"><parent link=\"b\"/><child link=\"a\"/>"
      "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint></robot>";
  EXPECT_TRUE(contains(urdf_error_of(loop), "urdfdom")) << urdf_error_of(loop);
  // A second parent joint of a link (urdfdom takes it): a loop back to the head.
  const std::string back = test_support::small_urdf(
      "<joint name=\"back\" type=\"fixed\"><parent link=\"m3\"/><child link=\"m1\"/></joint>");
  EXPECT_TRUE(contains(urdf_error_of(back), "link m1")) << urdf_error_of(back);
  EXPECT_TRUE(contains(urdf_error_of(back), "loop")) << urdf_error_of(back);
  // A cycle apart from the root (each of its links has one parent, so urdfdom finds one root).
  const std::string cycle = test_support::small_urdf(
      "<link name=\"c\"/><link name=\"d\"/>"
      "<joint name=\"cd\" type=\"fixed\"><parent link=\"c\"/><child link=\"d\"/></joint>"
      "<joint name=\"dc\" type=\"fixed\"><parent link=\"d\"/><child link=\"c\"/></joint>");
  EXPECT_TRUE(contains(urdf_error_of(cycle), "loop")) << urdf_error_of(cycle);
  const std::string orphan =
      "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/>"
      "<joint name=\"ab\" type=\"revolute\"><parent link=\"zz\"/><child link=\"b\"/>"
      "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint></robot>";
  EXPECT_TRUE(contains(urdf_error_of(orphan), "urdfdom")) << urdf_error_of(orphan);
}

TEST(UrdfRobot, NonFiniteAndHugeNumbersAreErrors) {
  for (const char* origin : {"nan 0 0", "0 0 1e400", "0 0 1e7", "inf 0 0"}) {
    const std::string e = urdf_error_of(test_support::small_urdf("", "revolute", origin));
    EXPECT_TRUE(contains(e, "j0") || contains(e, "urdfdom")) << origin << ": " << e;
  }
}

TEST(UrdfRobot, TooManyLinksOrBytesAreRefusedBeforeParsing) {
  std::string many = "<robot name=\"r\">";
  for (int i = 0; i <= 10000; ++i) {
    many += "<link name=\"l" + std::to_string(i) + "\"/>";
  }
  many += "</robot>";
  EXPECT_TRUE(contains(urdf_error_of(many), "10000"));
  EXPECT_TRUE(contains(urdf_error_of(std::string((16u << 20) + 1, ' ')), "16 MiB"));
}

TEST(UrdfRobot, GaitFileNamesItsRobotRelativeToItself) {
  const std::string gait_text = R"({"format": "gaittrust.gait/1", "name": "g",
    "robot": {"joints": 12, "urdf": "../data/robots/lab_snake.urdf", "camera_axis": "-z",
              "joint_signs": [1, -1, 1, -1, 1, -1, 1, -1, 1, -1, 1, -1]},
    "lateral": {"amplitude_rad": 0.6, "spatial_freq_cycles": 0.0465},
    "dorsal": {"amplitude_rad": 0.6, "spatial_freq_cycles": 0.0465},
    "dorsal_phase_shift_rad": 2.356})";
  const std::string gait_path = std::string(GAITTRUST_SOURCE_DIR) + "/tests/unit/g.gait.json";
  const Gait g = io::parse_gait(gait_text, gait_path);
  EXPECT_EQ(g.robot.source.urdf, "../data/robots/lab_snake.urdf");
  // Written back as read.
  EXPECT_EQ(io::parse_gait(io::format_gait(g), "again"), g);
  const auto robot = io::load_gait_robot(g, gait_path, {});
  ASSERT_TRUE(robot);
  EXPECT_EQ(robot->joints[1].sign, -1.0);
  // A wrong length or sign is an error naming the key.
  for (const char* bad : {R"("joint_signs": [1, 1])", R"("joint_signs": [1,1,1,1,1,1,1,1,1,1,1,2])",
                          R"("camera_axis": "up")", R"("joint_offsets_rad": [0])"}) {
    std::string text = gait_text;
    const std::size_t at = text.find("\"camera_axis\"");
    text.insert(at, std::string(bad) + ", ");
    // The inserted key comes first; a duplicate key is a syntax error, also an InputError.
    EXPECT_THROW(io::parse_gait(text, gait_path), InputError) << bad;
  }
  // A wrong joint count names both numbers.
  Gait sixteen = g;
  sixteen.robot.joints = 16;
  sixteen.robot.source.joint_signs.clear();
  try {
    io::load_gait_robot(sixteen, gait_path, {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_TRUE(contains(e.what(), "12") && contains(e.what(), "16")) << e.what();
  }
}

TEST(UrdfRobot, VectorisedAndSampleBySamplePathsAgree) {
  // A moved root takes the sample-by-sample path (the kernel needs the head frame at the
  // identity); a camera on a later link too. Both must give the kernel path's curve where the
  // geometry is the same.
  Gait g = *find_preset("slither");
  g.robot.joints = 12;
  g.robot.camera_mount.pitch_deg = 25.0;
  RobotChain chain = io::read_urdf_robot(kLabSnake, {});
  chain.joints[4].offset_rad = 0.3;
  chain.joints[7].sign = -1.0;
  RobotChain moved = chain;
  moved.root_pose = Eigen::Translation3d(0.2, 0.1, -3.0) *
                    Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -1.0, 0.4).normalized());
  const DeviationCurve a = compute_curve(g, std::make_shared<const RobotChain>(chain), 300);
  const DeviationCurve b = compute_curve(g, std::make_shared<const RobotChain>(moved), 300);
  for (int i = 0; i < 300; ++i) {
    ASSERT_NEAR(a.deviation_deg[i], b.deviation_deg[i], 1e-9) << i;
    ASSERT_NEAR(a.angular_speed_rad_cycle[i], b.angular_speed_rad_cycle[i], 1e-8) << i;
  }
}

TEST(UrdfRobot, SimulatedCameraOnTheRobotDeviatesAsItsCurve) {
  // The simulation's motion model on a URDF robot (simulate --robot): the optical axis against
  // world +x is the robot's head deviation at that frame's phase.
  Gait g = *find_preset("sidewind");
  g.robot.joints = 12;
  MotionSettings s;
  s.robot = std::make_shared<const RobotChain>(io::read_urdf_robot(kLabSnake, {}));
  const MotionModel m(g, s);
  const DeviationCurve curve = compute_curve(g, s.robot, 100);
  for (int i = 0; i < 100; ++i) {
    const double t = i / 100.0;  // one cycle per second: sample i
    const Eigen::Vector3d z = m.world_from_camera(t).linear().col(2);
    ASSERT_NEAR(angle_between_deg(z, Eigen::Vector3d::UnitX()), curve.deviation_deg[i], 1e-9) << i;
  }
}
