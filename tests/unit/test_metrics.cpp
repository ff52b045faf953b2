// Trajectory reading, TUM-rule association, Umeyama alignment, ATE and RPE: reference numbers from
// evo 1.36.5 and the TUM benchmark rule (tests/data/README.md), properties, and bad input.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <gaittrust/error.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <gaittrust/slam/metrics.hpp>
#include <random>

using namespace gaittrust;

namespace {

Trajectory data(const std::string& name) {
  return io::read_trajectory_file(GAITTRUST_SOURCE_DIR "/tests/data/" + name);
}

struct Reference {
  const char* estimate;
  const char* groundtruth;
  std::size_t pairs;
  double rmse, mean, median, max, sim3_rmse, sim3_scale, rpe_rmse;
};

const Reference kReferences[] = {
    {"freiburg1_xyz-rgbdslam.txt", "freiburg1_xyz-groundtruth.txt", 786, 0.013473, 0.012029,
     0.011176, 0.034727, 0.013394, 1.007924, 0.005759},
    {"freiburg1_xyz-ORB_kf_mono.txt", "freiburg1_xyz-groundtruth.txt", 32, 0.024302, 0.022598,
     0.021091, 0.042735, 0.009755, 1.105622, 0.025266},
    {"KITTI_00_ORB.txt", "KITTI_00_gt.txt", 4541, 1.303450, 1.156997, 1.065625, 3.587949, 0.937709,
     1.004698, 0.028120},
};

}  // namespace

TEST(Metrics, ReproducesReferenceNumbers) {
  for (const auto& ref : kReferences) {
    const Trajectory est = data(ref.estimate), gt = data(ref.groundtruth);
    const AteResult se3 = absolute_trajectory_error(est, gt, Alignment::se3);
    EXPECT_EQ(se3.pairs, ref.pairs) << ref.estimate;
    // The table gives 6 decimals: agreement to 1e-5 m, in fact to rounding.
    EXPECT_NEAR(se3.rmse_m, ref.rmse, 1e-5) << ref.estimate;
    EXPECT_NEAR(se3.mean_m, ref.mean, 1e-5) << ref.estimate;
    EXPECT_NEAR(se3.median_m, ref.median, 1e-5) << ref.estimate;
    EXPECT_NEAR(se3.max_m, ref.max, 1e-5) << ref.estimate;
    EXPECT_EQ(se3.scale, 1.0);
    const AteResult sim3 = absolute_trajectory_error(est, gt, Alignment::sim3);
    EXPECT_NEAR(sim3.rmse_m, ref.sim3_rmse, 1e-5) << ref.estimate;
    EXPECT_NEAR(sim3.scale, ref.sim3_scale, 1e-5) << ref.estimate;
    const RpeResult rpe = relative_pose_error(est, gt, 1, Alignment::se3);
    EXPECT_EQ(rpe.pairs, ref.pairs - 1);
    EXPECT_NEAR(rpe.trans_rmse_m, ref.rpe_rmse, 1e-5) << ref.estimate;
  }
}

TEST(Metrics, RgbdslamHeaderIsAComment) {
  const Trajectory t = data("freiburg1_xyz-rgbdslam.txt");
  EXPECT_TRUE(t.stamped);
  EXPECT_EQ(t.poses.size(), 788u);
  EXPECT_FALSE(data("KITTI_00_gt.txt").stamped);
}

TEST(Association, GreedyByDtEachStampOnce) {
  Trajectory est, gt;
  auto at = [](double t) {
    StampedPose p;
    p.timestamp_s = t;
    return p;
  };
  for (double t : {1.000, 1.012, 2.000}) est.poses.push_back(at(t));
  for (double t : {1.010, 1.030, 2.0199, 2.02}) gt.poses.push_back(at(t));
  // 1.012 takes 1.010 (dt 0.002) first; 1.000 then has only 1.030 (dt 0.030 >= 0.02): unmatched.
  // 2.000 matches 2.0199 (dt < 0.02) but not 2.02 (|dt| < max_dt is strict).
  const auto pairs = associate(est, gt, 0.02);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0], (std::pair<std::size_t, std::size_t>{1, 0}));
  EXPECT_EQ(pairs[1], (std::pair<std::size_t, std::size_t>{2, 2}));
}

TEST(Umeyama, RecoversAKnownSimilarity) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  Similarity truth;
  truth.rotation = Eigen::AngleAxisd(1.1, Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized())
                       .toRotationMatrix();
  truth.translation = Eigen::Vector3d(3, -2, 0.5);
  truth.scale = 2.5;
  std::vector<Eigen::Vector3d> from, to;
  for (int i = 0; i < 50; ++i) {
    from.emplace_back(u(rng), u(rng), u(rng));
    to.push_back(truth.apply(from.back()));
  }
  const Similarity s = umeyama(from, to, true);
  EXPECT_LT((s.rotation - truth.rotation).norm(), 1e-12);
  EXPECT_LT((s.translation - truth.translation).norm(), 1e-12);
  EXPECT_NEAR(s.scale, 2.5, 1e-12);
  const Similarity r = umeyama(from, to, false);
  EXPECT_EQ(r.scale, 1.0);
  EXPECT_LT((r.rotation - truth.rotation).norm(), 1e-12);  // rotation unaffected by scale
  EXPECT_THROW(umeyama({from[0], from[1]}, {to[0], to[1]}, true), std::invalid_argument);
}

TEST(Metrics, RigidlyMovedCopyHasZeroErrorAfterAlignment) {
  Trajectory gt = data("freiburg1_xyz-groundtruth.txt");
  Trajectory est = gt;
  const Eigen::Isometry3d m =
      Eigen::Translation3d(1, 2, 3) * Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ());
  for (auto& p : est.poses) {
    const Eigen::Isometry3d q = m * p.isometry();
    p.position = q.translation();
    p.orientation = Eigen::Quaterniond(q.linear());
  }
  EXPECT_LT(absolute_trajectory_error(est, gt, Alignment::se3).rmse_m, 1e-9);
  EXPECT_GT(absolute_trajectory_error(est, gt, Alignment::none).rmse_m, 1.0);
  EXPECT_LT(relative_pose_error(est, gt, 5, Alignment::se3).trans_rmse_m, 1e-9);
}

namespace {
std::string metrics_error_of(const std::string& text) {
  try {
    io::parse_trajectory(text, "bad.txt");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEST(TrajectoryErrors, NameFileAndLine) {
  const std::string good = "1 0 0 0 0 0 0 1\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "line 1"},
      {"# only a comment\n", "line 1"},
      {"1 2 3\n", "line 1"},
      {good + "2 0 0 0 0 0 1\n", "line 2"},
      {good + "2 0 0 nan 0 0 0 1\n", "line 2"},
      {good + "2 0 0 0 0 0 0 0\n", "line 2"},
      {good + "0.5 0 0 0 0 0 0 1\n", "line 2"},
      {good + "2 0 0 x 0 0 0 1\n", "line 2"},
      {"1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0 0 1 0 0 0 0 1\n", "line 2"},
      {"2 0 0 0 0 1 0 0 0 0 1 0\n", "line 1"},
      {good + "2 0 0 1e999 0 0 0 1\n", "line 2"},
  };
  for (const auto& [text, where] : cases) {
    const std::string msg = metrics_error_of(text);
    EXPECT_EQ(msg.rfind("bad.txt: " + where, 0), 0u) << text << " -> " << msg;
    EXPECT_NE(msg.find("expected"), std::string::npos) << msg;
  }
}

TEST(TrajectoryErrors, RepeatedStampKeepsLastRowAndWarns) {
  const Trajectory t =
      io::parse_trajectory("1 0 0 0 0 0 0 1\n1 5 0 0 0 0 0 1\n2 0 0 0 0 0 0 1\n", "r.txt");
  ASSERT_EQ(t.poses.size(), 2u);
  EXPECT_EQ(t.poses[0].position.x(), 5.0);
  ASSERT_EQ(t.warnings.size(), 1u);
  EXPECT_NE(t.warnings[0].find("r.txt: line 2"), std::string::npos);
}

TEST(TrajectoryFormat, TumRoundTrip) {
  const Trajectory t = data("freiburg1_xyz-ORB_kf_mono.txt");
  const Trajectory back = io::parse_trajectory(io::format_tum(t), "mem");
  ASSERT_EQ(back.poses.size(), t.poses.size());
  for (std::size_t i = 0; i < t.poses.size(); ++i) {
    EXPECT_EQ(back.poses[i].timestamp_s, t.poses[i].timestamp_s);
    EXPECT_EQ(back.poses[i].position, t.poses[i].position);
    EXPECT_LT((back.poses[i].orientation.coeffs() - t.poses[i].orientation.coeffs()).norm(), 1e-15);
  }
}
