// The motion objectives without physics: the commanded joint speed against its closed form, the
// new names and constraints, and the refusal of physics objectives in a build without MuJoCo.
#include <gtest/gtest.h>

#include <gaittrust/error.hpp>
#include <gaittrust/model/presets.hpp>
#include <numbers>

#include "optimize/motion_objectives.hpp"
#include "optimize/trust_objectives.hpp"

namespace {

using namespace gaittrust;
using namespace gaittrust::optimize;

// A lateral wave alone, A sin(k omega t + ...): its joints peak at k A |omega| rad/s.
Gait lateral_only(double amplitude_rad, int k, double omega_rad_s) {
  Gait g;
  g.name = "lateral only";
  g.lateral.amplitude_rad = amplitude_rad;
  g.lateral.spatial_freq_rad = 0.7;
  g.lateral.temporal_multiplier = k;
  g.dorsal.amplitude_rad = 0.0;
  g.temporal_freq_rad_s = omega_rad_s;
  return g;
}

TEST(MotionObjectives, CommandedJointSpeedIsKTimesAmplitudeTimesOmega) {
  for (const auto& [a, k, omega] : {std::tuple{0.5, 1, 2.0 * std::numbers::pi},
                                    std::tuple{0.3, 2, 4.0}, std::tuple{0.8, 1, -3.0}}) {
    const double expected = k * a * std::abs(omega);
    // 4096 steps of phase: the largest step falls short of the peak by (pi k / 4096)^2 / 6.
    EXPECT_NEAR(commanded_peak_joint_speed_rad_s(lateral_only(a, k, omega)), expected,
                1e-5 * expected)
        << a << " " << k << " " << omega;
  }
  // Twice the rate, twice the speed; no motion, none.
  const Gait slither = *find_preset("slither");
  Gait faster = slither;
  faster.temporal_freq_rad_s *= 2.0;
  EXPECT_NEAR(commanded_peak_joint_speed_rad_s(faster),
              2.0 * commanded_peak_joint_speed_rad_s(slither), 1e-12);
  Gait still = slither;
  still.lateral.amplitude_rad = still.dorsal.amplitude_rad = 0.0;
  still.lateral.amplitude_slope_rad = still.dorsal.amplitude_slope_rad = 0.0;
  EXPECT_EQ(commanded_peak_joint_speed_rad_s(still), 0.0);
}

TEST(MotionObjectives, NamesColumnsAndDirections) {
  const auto list =
      parse_objective_list("speed,cost-of-transport,trusted-frames-per-m,joint-speed", "o");
  ASSERT_EQ(list.size(), 4u);
  EXPECT_EQ(objective_def(list[0]).column, "distance_m_per_cycle");
  EXPECT_TRUE(objective_def(list[0]).maximise);
  EXPECT_FALSE(objective_def(list[1]).maximise);
  EXPECT_TRUE(objective_def(list[2]).maximise);
  EXPECT_EQ(objective_def(list[3]).column, "joint_speed_rad_s");
  EXPECT_TRUE(objective_def(list[0]).needs_physics && objective_def(list[1]).needs_physics &&
              objective_def(list[2]).needs_physics);
  EXPECT_FALSE(objective_def(list[3]).needs_physics);  // the commands' own, no run
  const Constraint c = parse_constraint("joint-speed<=3", "c");
  EXPECT_EQ(c.objective, Objective::joint_speed);
  EXPECT_DOUBLE_EQ(c.violation(3.5), 0.5);
  EXPECT_THROW(check_constraints_satisfiable(
                   {parse_constraint("speed>=0.5", "c"), parse_constraint("speed<=0.1", "c")},
                   "--constraint"),
               InputError);
  // A speed has no upper bound of 1, unlike a share.
  EXPECT_NO_THROW(check_constraints_satisfiable({parse_constraint("speed>=2", "c")}, "c"));
  EXPECT_THROW(check_constraints_satisfiable({parse_constraint("trusted-share>=2", "c")}, "c"),
               InputError);
}

TEST(MotionObjectives, PhysicsObjectivesNeedAPhysicsBuild) {
  const auto physics = parse_objective_list("trusted-share,speed", "o");
  const auto trust_only = parse_objective_list("trusted-share,blur", "o");
  const std::vector<Constraint> none;
  EXPECT_NO_THROW(check_physics_available(physics, none, true));
  EXPECT_NO_THROW(
      check_physics_available(trust_only, {parse_constraint("joint-speed<=3", "c")}, false));
  try {
    check_physics_available(physics, none, false);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--objectives"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("speed needs the physics library"), std::string::npos)
        << e.what();
  }
  try {
    check_physics_available(trust_only, {parse_constraint("cost-of-transport<=3", "c")}, false);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--constraint"), std::string::npos) << e.what();
  }
}

}  // namespace
