// The body model from a robot (docs/physics.md "The model"): the built-in chain's capsules, a
// URDF's collision shapes and inertials (carried by io::read_urdf_robot), the solids' inertia and
// the warning for an implausible one.
#include <gtest/gtest.h>

#include <gaittrust/io/urdf_robot.hpp>
#include <gaittrust/physics/body_model.hpp>
#include <gaittrust/physics/link_inertia.hpp>

namespace gaittrust::physics {
namespace {

const std::string kLabSnake = GAITTRUST_SOURCE_DIR "/tests/data/robots/lab_snake.urdf";

TEST(BodyModel, TheBuiltInChainsCapsulesRunCentreToCentre) {
  Robot robot;
  robot.joints = 4;
  robot.module_length_m = 0.1;
  const RobotChain chain = builtin_chain(robot);
  const std::vector<LinkSegment> segs = link_segments(chain);
  ASSERT_EQ(segs.size(), 5u);
  // Each module's capsule spans its own length L along -z of its frame, its centre the module's.
  for (std::size_t k = 0; k < segs.size(); ++k) {
    EXPECT_NEAR((segs[k].to - segs[k].from).norm(), 0.1, 1e-12) << k;
    const Eigen::Vector3d centre = 0.5 * (segs[k].from + segs[k].to);
    EXPECT_TRUE(centre.isApprox(chain.points[k].offset_m, 1e-12) ||
                (centre - chain.points[k].offset_m).norm() < 1e-12)
        << k;
  }
  const BodyModel model = body_model(chain, LocomotionSettings{});
  EXPECT_NEAR(model.total_mass_kg, 5 * 0.15, 1e-12);
  EXPECT_TRUE(model.warnings.empty());
}

TEST(BodyModel, TheStartPoseLaysTheChainAlongMinusXWithItsLateralAxisUp) {
  const RobotChain chain = builtin_chain(Robot{});
  const Eigen::Matrix3d r = start_orientation(chain, 0);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
  // Head frame: the chain runs back along its -z, joint 0 turns about its -x.
  EXPECT_TRUE((r * -Eigen::Vector3d::UnitZ()).isApprox(-Eigen::Vector3d::UnitX(), 1e-12));
  EXPECT_TRUE((r * -Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
}

TEST(LinkInertia, TwoHalvesOfABoxAreTheBox) {
  ChainShape whole{"a", ShapeKind::box, Eigen::Isometry3d::Identity(), {0.4, 0.1, 0.2}};
  ChainShape half = whole;
  half.size.x() = 0.2;
  half.pose.translation().x() = 0.1;
  ChainShape other = half;
  other.pose.translation().x() = -0.1;
  const MassPart parts[] = {solid_part(half, 1.0), solid_part(other, 1.0)};
  const MassPart sum = combine(parts);
  const MassPart expected = solid_part(whole, 2.0);
  EXPECT_NEAR(sum.mass_kg, 2.0, 1e-15);
  EXPECT_TRUE(sum.centre.isZero(1e-15));
  EXPECT_TRUE(sum.inertia_kg_m2.isApprox(expected.inertia_kg_m2, 1e-12))
      << sum.inertia_kg_m2 << "\n"
      << expected.inertia_kg_m2;
  // A turned cylinder: its moments follow its axis.
  ChainShape cyl{"c", ShapeKind::cylinder, Eigen::Isometry3d::Identity(), {0.1, 1.0, 0.0}};
  cyl.pose.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3d i = solid_part(cyl, 2.0).inertia_kg_m2;
  EXPECT_NEAR(i(0, 0), 2.0 * 0.01 / 2.0, 1e-12);  // about its own axis, now world x
  EXPECT_NEAR(i(2, 2), 2.0 * (3 * 0.01 + 1.0) / 12.0, 1e-12);
}

TEST(BodyModel, AURDFsShapesAndMassesAndTheImplausibleInertiaNamed) {
  const RobotChain chain = io::read_urdf_robot(kLabSnake, RobotSource{});
  ASSERT_EQ(chain.bodies.size(), 13u);
  // Frame 0 (module_0_in) carries module_0_body's cylinder 0.0271 m along z, and three inertials.
  ASSERT_EQ(chain.bodies[0].shapes.size(), 1u);
  const ChainShape& c = chain.bodies[0].shapes[0];
  EXPECT_EQ(c.link, "module_0_body");
  EXPECT_EQ(c.kind, ShapeKind::cylinder);
  EXPECT_NEAR(c.size.x(), 0.0254, 1e-12);
  EXPECT_NEAR(c.size.y(), 0.0462, 1e-12);
  EXPECT_TRUE(c.pose.translation().isApprox(Eigen::Vector3d(0, 0, 0.0271), 1e-12));
  double mass = 0.0;
  for (const ChainInertial& in : chain.bodies[0].inertials) {
    mass += in.mass_kg;
  }
  EXPECT_NEAR(mass, 0.171, 1e-12);  // in 0.001 + body 0.17 (out has none)
  LocomotionSettings s;
  s.inertia = InertiaSource::urdf;
  const BodyModel urdf = body_model(chain, s);
  EXPECT_NEAR(urdf.total_mass_kg, 13 * 0.171, 1e-9);
  ASSERT_FALSE(urdf.warnings.empty());
  EXPECT_NE(urdf.warnings.front().find("module_0_body"), std::string::npos)
      << urdf.warnings.front();
  EXPECT_NE(urdf.mjcf.find("type=\"cylinder\""), std::string::npos);
  // Recomputed from the shapes: no warning, the same mass.
  s.inertia = InertiaSource::geometry;
  const BodyModel geometry = body_model(chain, s);
  EXPECT_TRUE(geometry.warnings.empty());
  EXPECT_NEAR(geometry.total_mass_kg, urdf.total_mass_kg, 1e-9);
  // The ratio itself: 420 + 420 + 550 kg m^2 against a 0.17 kg cylinder's.
  const ChainInertial& body = chain.bodies[0].inertials[0].link == "module_0_body"
                                  ? chain.bodies[0].inertials[0]
                                  : chain.bodies[0].inertials[1];
  const double solid =
      0.17 * (2 * (3 * 0.0254 * 0.0254 + 0.0462 * 0.0462) / 12 + 0.0254 * 0.0254 / 2);
  EXPECT_NEAR(inertia_ratio(body, c), 1390.0 / solid, 1e-6 * 1390.0 / solid);
}

}  // namespace
}  // namespace gaittrust::physics
