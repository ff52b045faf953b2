// Gating by trust on constructed cases whose result is known by hand, and phase logs.
#include <gtest/gtest.h>

#include <gaittrust/error.hpp>
#include <gaittrust/io/phase_log_file.hpp>
#include <gaittrust/slam/gating.hpp>
#include <numbers>

using namespace gaittrust;

namespace {

// Ten poses at t = 0, 0.1, ..., 0.9 s, x = t.
Trajectory ten_poses() {
  Trajectory t;
  for (int i = 0; i < 10; ++i) {
    StampedPose p;
    p.timestamp_s = i / 10.0;
    p.position.x() = i / 10.0;
    t.poses.push_back(p);
  }
  return t;
}

TrustTable step(double begin, double end, double trust = 1.0) {
  TrustTable t;
  t.intervals = {{begin, end, trust}};
  return t;
}

}  // namespace

TEST(Gating, GaitPhaseSourceDropsByHand) {
  // One cycle per second with t0 = -0.05: pose i has phase 0.05 + i / 10 (away from the interval
  // ends). Trusted [0.2, 0.5): poses 2, 3, 4 (phases 0.25, 0.35, 0.45) stay.
  const auto g =
      gate_trajectory(ten_poses(), gait_phase_source(2 * std::numbers::pi, -0.05), step(0.2, 0.5));
  ASSERT_EQ(g.kept.poses.size(), 3u);
  EXPECT_DOUBLE_EQ(g.kept.poses[0].timestamp_s, 0.2);
  EXPECT_DOUBLE_EQ(g.kept.poses[2].timestamp_s, 0.4);
  EXPECT_EQ(g.dropped, 7u);
  EXPECT_EQ(g.outside_phase_log, 0u);
}

TEST(Gating, WrappingIntervalAndFractionalTrust) {
  // Trusted [0.9, 0.1) with G = 0.5: phases 0.95 (pose 9) and 0.05 (pose 0) stay, weighted 0.5.
  const auto g = gate_trajectory(ten_poses(), gait_phase_source(2 * std::numbers::pi, -0.05),
                                 step(0.9, 0.1, 0.5));
  ASSERT_EQ(g.kept.poses.size(), 2u);
  EXPECT_DOUBLE_EQ(g.kept.poses[0].timestamp_s, 0.0);
  EXPECT_DOUBLE_EQ(g.kept.poses[1].timestamp_s, 0.9);
  EXPECT_EQ(g.trust, (std::vector<double>{0.5, 0.5}));
}

TEST(PhaseLog, InterpolatesTheUnwrappedPhase) {
  const PhaseLog log = io::parse_phase_log("timestamp_s,phase\n0,0.9\n1,0.1\n2,0.3\n", "p.csv");
  // 0.9 -> 0.1 is a step of +0.2 the short way round: at t = 0.25 the phase is 0.95.
  EXPECT_NEAR(*log.phase_at(0.25), 0.95, 1e-12);
  EXPECT_NEAR(*log.phase_at(0.5), 0.0, 1e-12);
  EXPECT_NEAR(*log.phase_at(1.5), 0.2, 1e-12);
  EXPECT_FALSE(log.phase_at(-0.1).has_value());
  EXPECT_FALSE(log.phase_at(2.1).has_value());
  // Poses outside the log's span are dropped and counted.
  const auto g = gate_trajectory(
      ten_poses(), [&](double t) { return log.phase_at(t * 10 - 5); }, step(0.0, 1.0));
  // t * 10 - 5 lies in the log's span [0, 2] for poses 5, 6, 7 only.
  EXPECT_EQ(g.outside_phase_log, 7u);
  EXPECT_EQ(g.kept.poses.size(), 3u);
}

TEST(PhaseLog, BadInputNamesTheLine) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "line 1"},
      {"time,phase\n0,0\n1,0.5\n", "line 1"},
      {"timestamp_s,phase\n0,0\n", "line 2"},
      {"timestamp_s,phase\n0,0\n1,1.0\n", "line 3"},
      {"timestamp_s,phase\n0,0\n0,0.5\n", "line 3"},
      {"timestamp_s,phase\n0,0\n1,nan\n", "line 3"},
      {"timestamp_s,phase\n0,0\n1\n", "line 3"},
  };
  for (const auto& [text, where] : cases) {
    std::string msg = "(no error)";
    try {
      io::parse_phase_log(text, "p.csv");
    } catch (const InputError& e) {
      msg = e.what();
    }
    EXPECT_EQ(msg.rfind("p.csv: " + where, 0), 0u) << text << " -> " << msg;
  }
}
