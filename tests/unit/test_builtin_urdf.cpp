// `robot urdf` (io/builtin_urdf.hpp, conventions.md 18): the built-in chain written as URDF reads
// back as the same chain, so its curve equals the built-in kernel's on every preset and on random
// gaits; the module's mass, radius and limits are in the file.
#include <gtest/gtest.h>

#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/io/builtin_urdf.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/io/urdf_robot.hpp>
#include <gaittrust/model/chain_curve.hpp>
#include <gaittrust/model/curve.hpp>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/text/number_format.hpp>
#include <memory>
#include <random>
#include <sstream>

#include "../support/run_program.hpp"
#include "test_support.hpp"

using namespace gaittrust;

namespace {

// The largest deviation difference (deg) between the built-in kernel and the exported URDF.
double urdf_curve_difference_deg(const Gait& g, int samples) {
  const auto chain = std::make_shared<const RobotChain>(
      io::parse_urdf_robot(io::format_builtin_urdf(g, "g"), "snake.urdf", {}));
  const DeviationCurve kernel = compute_curve(g, samples);
  const DeviationCurve urdf = compute_curve(g, chain, samples);
  EXPECT_EQ(kernel.samples, urdf.samples);
  double d = 0.0;
  for (int i = 0; i < kernel.samples; ++i) {
    d = std::max(d, std::fabs(kernel.deviation_deg[i] - urdf.deviation_deg[i]));
    d = std::max(d, std::fabs(kernel.angular_speed_rad_cycle[i] - urdf.angular_speed_rad_cycle[i]) *
                        180.0 / std::numbers::pi * 1e-3);
  }
  return d;
}

}  // namespace

TEST(BuiltinUrdf, EveryPresetsCurveIsTheBuiltinOne) {
  for (const Gait& g : presets()) {
    EXPECT_LE(urdf_curve_difference_deg(g, 1000), 1e-9) << g.name;
  }
}

TEST(BuiltinUrdf, RandomGaitsCurvesAreTheBuiltinOnes) {
  std::mt19937 rng(2222);
  std::uniform_real_distribution<double> length(0.02, 0.3);
  for (int trial = 0; trial < 20; ++trial) {
    Gait g = test_support::random_gait(rng, 2 + trial * 3);
    g.robot.module_length_m = length(rng);
    EXPECT_LE(urdf_curve_difference_deg(g, 400), 1e-9) << "random gait " << trial;
  }
}

TEST(BuiltinUrdf, PointsAreTheModuleCentresAndWithoutTheMarkerTheJoints) {
  Gait g = *find_preset("sidewind");
  g.robot.joints = 4;
  const std::string urdf = io::format_builtin_urdf(g, "g");
  const RobotChain chain = io::parse_urdf_robot(urdf, "snake.urdf", {});
  const RobotChain builtin = builtin_chain(g.robot);
  ASSERT_EQ(chain.points.size(), builtin.points.size());
  for (std::size_t k = 0; k < chain.points.size(); ++k) {
    EXPECT_EQ(chain.points[k].frame, builtin.points[k].frame);
    EXPECT_EQ(chain.points[k].offset_m, builtin.points[k].offset_m) << k;
  }
  // Renaming the marker links makes them ordinary sensor links: the points fall back to the link
  // origins, the joints, and the curve differs (the marker is what makes it equal).
  std::string renamed = urdf;
  for (std::size_t at = renamed.find("_chassis_point"); at != std::string::npos;
       at = renamed.find("_chassis_point", at)) {
    renamed.replace(at, 14, "_sensor_plate");
  }
  const RobotChain plain = io::parse_urdf_robot(renamed, "snake.urdf", {});
  EXPECT_EQ(plain.points[1].offset_m, Eigen::Vector3d::Zero());
  const DeviationCurve a = compute_curve(g, std::make_shared<const RobotChain>(chain), 200);
  const DeviationCurve b = compute_curve(g, std::make_shared<const RobotChain>(plain), 200);
  double d = 0.0;
  for (int i = 0; i < a.samples; ++i) {
    d = std::max(d, std::fabs(a.deviation_deg[i] - b.deviation_deg[i]));
  }
  EXPECT_GT(d, 0.1);
}

TEST(BuiltinUrdf, MassRadiusAndLimitsAreWritten) {
  Gait g = *find_preset("slither");
  g.robot.module_mass_kg = 0.2;
  g.robot.module_radius_m = 0.03;
  const std::string plain = io::format_builtin_urdf(g, "g");
  EXPECT_NE(plain.find("<mass value=\"0.2\"/>"), std::string::npos);
  EXPECT_NE(plain.find("<cylinder radius=\"0.03\" length=\"0.0639\"/>"), std::string::npos);
  EXPECT_EQ(plain.find("<limit"), std::string::npos);
  const RobotChain unlimited = io::parse_urdf_robot(plain, "snake.urdf", {});
  EXPECT_TRUE(std::isinf(unlimited.max_joint_speed_rad_s()));
  g.robot.max_joint_speed_rad_s = 3.0;
  const RobotChain speed = io::parse_urdf_robot(io::format_builtin_urdf(g, "g"), "s.urdf", {});
  EXPECT_EQ(speed.max_joint_speed_rad_s(), 3.0);
  EXPECT_TRUE(std::isinf(speed.max_joint_torque_nm()));
  g.robot.max_joint_torque_nm = 7.0;
  const RobotChain both = io::parse_urdf_robot(io::format_builtin_urdf(g, "g"), "s.urdf", {});
  EXPECT_EQ(both.max_joint_torque_nm(), 7.0);
  // Solid cylinder: izz = m r^2 / 2.
  EXPECT_NE(plain.find("izz=\"" + io::format_number(0.5 * 0.2 * 0.03 * 0.03) + "\""),
            std::string::npos);
}

TEST(BuiltinUrdf, GaitKeysRoundTripAndAreChecked) {
  Gait g = *find_preset("sidewind");
  const std::string plain = io::format_gait(g);
  EXPECT_NE(plain.find("\"module_mass_kg\": 0.15"), std::string::npos);
  EXPECT_NE(plain.find("\"max_joint_speed_rad_s\": 0"), std::string::npos);  // 0: none
  g.robot.max_joint_speed_rad_s = 2.5;
  g.robot.max_joint_torque_nm = 1.5;
  g.robot.module_radius_m = 0.02;
  EXPECT_EQ(io::parse_gait(io::format_gait(g), "g.gait.json"), g);
  std::string bad = io::format_gait(g);
  bad.replace(bad.find("\"module_mass_kg\": 0.15"), 22, "\"module_mass_kg\": 0");
  try {
    io::parse_gait(bad, "bad.gait.json");
    FAIL() << "a zero mass was taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("robot.module_mass_kg"), std::string::npos) << e.what();
  }
}

TEST(BuiltinUrdf, AGaitNamingItsOwnUrdfIsRefused) {
  Gait g = *find_preset("sidewind");
  g.robot.source.urdf = "lab.urdf";
  EXPECT_THROW(io::format_builtin_urdf(g, "g.gait.json"), InputError);
}

TEST(BuiltinUrdf, CliCurveOnTheExportedUrdfEqualsTheBuiltinCurve) {
  const std::string urdf = (test_support::scratch() / "slither.urdf").string();
  const auto wrote = test_support::run("robot urdf --preset slither --out '" + urdf + "'");
  ASSERT_EQ(wrote.code, 0) << wrote.err;
  const auto builtin = test_support::run("curve --preset slither --samples 500");
  const auto on_urdf =
      test_support::run("curve --preset slither --samples 500 --robot '" + urdf + "'");
  ASSERT_EQ(on_urdf.code, 0) << on_urdf.err;
  // Printed in shortest round-trip form: the two paths differ in the last digits only.
  auto rows = [](const std::string& csv) {
    std::vector<std::vector<double>> out;
    std::istringstream in(csv);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      std::vector<double> r;
      std::istringstream cells(line);
      for (std::string c; std::getline(cells, c, ',');) {
        r.push_back(std::stod(c));
      }
      out.push_back(r);
    }
    return out;
  };
  const auto a = rows(builtin.out), b = rows(on_urdf.out);
  ASSERT_EQ(a.size(), 500u);
  ASSERT_EQ(b.size(), a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i][0], b[i][0]);
    EXPECT_NEAR(a[i][1], b[i][1], 1e-9) << i;
    EXPECT_NEAR(a[i][2], b[i][2], 1e-9 * std::max(1.0, std::fabs(a[i][2]))) << i;
  }
  const auto bad = test_support::run("robot urdf --preset nosuch --out '" + urdf + "x'");
  EXPECT_EQ(bad.code, 2);
  EXPECT_FALSE(std::filesystem::exists(urdf + "x"));
}
