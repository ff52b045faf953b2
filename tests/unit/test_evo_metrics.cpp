// evo's APE and RPE (slam/evo_metrics): evo 1.36.5's reference numbers of tests/data/README.md
// under evo's association (nearest stamp within 0.01 s), its statistics, pose relations and
// alignments against plain formulas; EuRoC ground truth files; the zip and .npy writers.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <gaittrust/error.hpp>
#include <gaittrust/io/evo_result_file.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <gaittrust/slam/evo_metrics.hpp>
#include <gaittrust/text/npy_array.hpp>
#include <gaittrust/text/python_float.hpp>
#include <gaittrust/text/zip_archive.hpp>
#include <numbers>
#include <random>

using namespace gaittrust;

namespace {

Trajectory evo_data(const std::string& name) {
  return io::read_trajectory_file(GAITTRUST_SOURCE_DIR "/tests/data/" + name);
}

std::string evo_input_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

double scale_of(const Eigen::Matrix4d& m) {
  return std::cbrt(m.block<3, 3>(0, 0).determinant());
}

EvoOptions aligned(bool scale) {
  EvoOptions o;
  o.align = true;
  o.correct_scale = scale;
  return o;
}

// A random trajectory and a noisy, moved copy of it, stamped alike.
std::pair<Trajectory, Trajectory> random_pair(std::mt19937& rng, std::size_t n) {
  std::normal_distribution<double> noise(0.0, 0.02);
  Trajectory ref, est;
  const Eigen::Isometry3d offset = Eigen::Translation3d(1.0, -2.0, 0.5) *
                                   Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized());
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 0.1 * static_cast<double>(i);
    const Eigen::Isometry3d p = Eigen::Translation3d(std::sin(t), std::cos(0.5 * t), 0.1 * t) *
                                Eigen::AngleAxisd(t, Eigen::Vector3d::UnitZ());
    ref.poses.push_back(stamped_pose(t, p));
    Eigen::Isometry3d q = offset * p;
    q.translation() += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    q.linear() = q.linear() * Eigen::AngleAxisd(noise(rng), Eigen::Vector3d::UnitX()).matrix();
    est.poses.push_back(stamped_pose(t, q));
  }
  return {ref, est};
}

}  // namespace

TEST(EvoMetrics, ReproducesEvosReferenceNumbersForTum) {
  // tests/data/README.md, row "evo, <= 0.01 s nearest": 785 pairs.
  const Trajectory gt = evo_data("freiburg1_xyz-groundtruth.txt");
  const Trajectory est = evo_data("freiburg1_xyz-rgbdslam.txt");
  const EvoResult se3 = evo_ape(gt, est, aligned(false));
  EXPECT_EQ(se3.error.size(), 785u);
  EXPECT_EQ(se3.matched, 785u);
  EXPECT_EQ(se3.max_pairs, 788u);
  EXPECT_NEAR(se3.stats.rmse, 0.013470, 1e-6);
  EXPECT_NEAR(se3.stats.mean, 0.012024, 1e-6);
  EXPECT_NEAR(se3.stats.median, 0.011183, 1e-6);
  EXPECT_NEAR(se3.stats.max, 0.034760, 1e-6);
  EXPECT_EQ(se3.title, "APE w.r.t. translation part (m)\n(with SE(3) Umeyama alignment)");
  const EvoResult sim3 = evo_ape(gt, est, aligned(true));
  EXPECT_NEAR(sim3.stats.rmse, 0.013389, 1e-6);
  ASSERT_TRUE(sim3.alignment);
  EXPECT_NEAR(scale_of(*sim3.alignment), 1.008001, 1e-6);
  const EvoResult rpe = evo_rpe(gt, est, aligned(false));
  EXPECT_EQ(rpe.error.size(), 784u);
  EXPECT_NEAR(rpe.stats.rmse, 0.005764, 1e-6);
  EXPECT_EQ(rpe.title,
            "RPE w.r.t. translation part (m)\nfor delta = 1 (frames) using consecutive "
            "pairs\n(with SE(3) Umeyama alignment)");
}

TEST(EvoMetrics, ReproducesReferenceNumbersForKitti) {
  const Trajectory gt = evo_data("KITTI_00_gt.txt"), est = evo_data("KITTI_00_ORB.txt");
  const EvoResult se3 = evo_ape(gt, est, aligned(false));
  EXPECT_EQ(se3.error.size(), 4541u);
  EXPECT_NEAR(se3.stats.rmse, 1.303450, 1e-6);
  EXPECT_NEAR(se3.stats.mean, 1.156997, 1e-6);
  EXPECT_NEAR(se3.stats.median, 1.065625, 1e-6);
  EXPECT_NEAR(se3.stats.max, 3.587949, 1e-6);
  EXPECT_FALSE(se3.stamped);
  EXPECT_TRUE(se3.timestamps.empty());
  const EvoResult sim3 = evo_ape(gt, est, aligned(true));
  EXPECT_NEAR(sim3.stats.rmse, 0.937709, 1e-6);
  EXPECT_NEAR(scale_of(*sim3.alignment), 1.004698, 1e-6);
  EXPECT_NEAR(evo_rpe(gt, est, aligned(false)).stats.rmse, 0.028120, 1e-6);
}

TEST(EvoMetrics, StatisticsAreEvosNumpyDefinitions) {
  const ErrorStatistics s = error_statistics({4.0, 1.0, 3.0, 2.0});
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
  EXPECT_DOUBLE_EQ(s.sse, 30.0);
  EXPECT_DOUBLE_EQ(s.rmse, std::sqrt(7.5));
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(1.25));  // population (ddof 0), not sqrt(5/3)
  EXPECT_DOUBLE_EQ(error_statistics({5.0, 1.0, 3.0}).median, 3.0);
}

TEST(EvoMetrics, AssociationIsNearestWithinMaxDiffAndMayReuseAStamp) {
  Trajectory ref, est;
  for (double t : {0.0, 1.0, 2.0, 3.0, 4.0}) {
    ref.poses.push_back(stamped_pose(t, Eigen::Isometry3d::Identity()));
  }
  // 1.004 and 0.996 both take 1.0 (evo does not make pairs unique); 2.5 is tied between 2 and 3:
  // beyond 0.01 anyway; 3.01 is exactly at the bound (<=).
  for (double t : {0.996, 1.004, 2.5, 3.01}) {
    est.poses.push_back(stamped_pose(t, Eigen::Isometry3d::Identity()));
  }
  const auto pairs = associate_nearest(ref, est, 0.01 + 1e-12, 0.0);
  ASSERT_EQ(pairs.size(), 3u);
  EXPECT_EQ(pairs[0], (std::pair<std::size_t, std::size_t>{1, 0}));
  EXPECT_EQ(pairs[1], (std::pair<std::size_t, std::size_t>{1, 1}));
  EXPECT_EQ(pairs[2], (std::pair<std::size_t, std::size_t>{3, 3}));
  // A tie takes the first stamp (np.argmin); the offset shifts the estimate.
  const auto tie = associate_nearest(ref, est, 0.6, 0.0);
  EXPECT_EQ(tie[2], (std::pair<std::size_t, std::size_t>{2, 2}));
  const auto shifted = associate_nearest(ref, est, 0.001, -0.01);
  ASSERT_EQ(shifted.size(), 1u);
  EXPECT_EQ(shifted[0], (std::pair<std::size_t, std::size_t>{3, 3}));
}

TEST(EvoMetrics, PoseRelationsMatchTheirFormulas) {
  std::mt19937 rng(7);
  auto [ref, est] = random_pair(rng, 60);
  for (const auto& [name, rel] : std::vector<std::pair<std::string, PoseRelation>>{
           {"full", PoseRelation::full_transformation},
           {"rot_part", PoseRelation::rotation_part},
           {"angle_deg", PoseRelation::rotation_angle_deg},
           {"trans_part", PoseRelation::translation_part}}) {
    PoseRelation parsed;
    ASSERT_TRUE(parse_pose_relation(name, &parsed));
    EXPECT_EQ(parsed, rel);
    EvoOptions o;
    o.relation = rel;
    const EvoResult r = evo_ape(ref, est, o);
    ASSERT_EQ(r.error.size(), 60u);
    for (std::size_t i = 0; i < 60; ++i) {
      const Eigen::Matrix4d e =
          est.poses[i].isometry().matrix().inverse() * ref.poses[i].isometry().matrix();
      double want = 0;
      if (rel == PoseRelation::full_transformation) {
        want = (e - Eigen::Matrix4d::Identity()).norm();
      } else if (rel == PoseRelation::rotation_part) {
        want = (e.block<3, 3>(0, 0) - Eigen::Matrix3d::Identity()).norm();
      } else if (rel == PoseRelation::rotation_angle_deg) {
        // The angle from the trace, another way to the same number.
        const double c = std::clamp((e.block<3, 3>(0, 0).trace() - 1.0) / 2.0, -1.0, 1.0);
        want = std::acos(c) * 180.0 / std::numbers::pi;
      } else {
        want = (est.poses[i].position - ref.poses[i].position).norm();
      }
      EXPECT_NEAR(r.error[i], want, 1e-7) << name << " " << i;
    }
  }
  EXPECT_FALSE(parse_pose_relation("trans", nullptr));
}

TEST(EvoMetrics, AlignmentsUndoAKnownMotion) {
  // The estimate is the reference moved by a similarity: Sim(3) alignment brings the APE to 0, and
  // SE(3) alignment leaves the RPE of a rigid motion at 0 as well; origin alignment moves the
  // first pose exactly onto the reference's.
  Trajectory ref, est;
  const double s = 2.5;
  const Eigen::Matrix3d r = Eigen::AngleAxisd(1.1, Eigen::Vector3d(0, 1, 1).normalized()).matrix();
  const Eigen::Vector3d t(3, -1, 2);
  for (int i = 0; i < 40; ++i) {
    const double a = 0.2 * i;
    const Eigen::Isometry3d p = Eigen::Translation3d(std::cos(a), std::sin(a), 0.05 * a) *
                                Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ());
    ref.poses.push_back(stamped_pose(a, p));
    Eigen::Isometry3d q = p;
    q.translation() = s * (r * p.translation()) + t;
    q.linear() = r * p.linear();
    est.poses.push_back(stamped_pose(a, q));
  }
  const EvoResult sim3 = evo_ape(ref, est, aligned(true));
  EXPECT_LT(sim3.stats.max, 1e-9);
  EXPECT_NEAR(scale_of(*sim3.alignment), 1.0 / s, 1e-9);
  EXPECT_EQ(sim3.title, "APE w.r.t. translation part (m)\n(with Sim(3) Umeyama alignment)");
  EvoOptions origin;
  origin.align_origin = true;
  origin.relation = PoseRelation::full_transformation;
  const EvoResult o = evo_ape(ref, est, origin);
  EXPECT_LT(o.error.front(), 1e-9);
  EXPECT_EQ(o.title, "APE w.r.t. full transformation (unit-less)\n(with origin alignment)");
  EvoOptions none;
  EXPECT_GT(evo_ape(ref, est, none).stats.min, 0.5);
  EXPECT_EQ(evo_ape(ref, est, none).title, "APE w.r.t. translation part (m)\n(not aligned)");
  EvoOptions both = aligned(false);
  both.align_origin = true;
  EXPECT_NE(evo_input_error_of([&] { evo_ape(ref, est, both); }).find("--align_origin"),
            std::string::npos);
}

TEST(EvoMetrics, RpePairsFollowEvosFilters) {
  std::mt19937 rng(3);
  auto [ref, est] = random_pair(rng, 50);
  EvoOptions o;
  o.delta = 3;
  const EvoResult consecutive = evo_rpe(ref, est, o);
  EXPECT_EQ(consecutive.error.size(), 16u);  // ids 0, 3, ..., 48: 16 pairs
  EXPECT_EQ(consecutive.estimate.poses.size(), 17u);
  EXPECT_EQ(consecutive.timestamps.size(), 16u);
  EXPECT_DOUBLE_EQ(consecutive.timestamps.front(), est.poses[3].timestamp_s);
  o.all_pairs = true;
  EXPECT_EQ(evo_rpe(ref, est, o).error.size(), 47u);
  EXPECT_NE(evo_rpe(ref, est, o).title.find("for delta = 3 (frames) using all pairs"),
            std::string::npos);
  // Metres: each pair spans at least delta of the estimate's path.
  EvoOptions m;
  m.delta = 0.5;
  m.delta_unit = DeltaUnit::meters;
  const EvoResult metres = evo_rpe(ref, est, m);
  EXPECT_NE(metres.title.find("for delta = 0.5 (m)"), std::string::npos);
  EXPECT_GT(metres.error.size(), 2u);
  // Init-captures: clang 14 cannot capture structured bindings (a C++20 rule it lacks).
  EXPECT_NE(evo_input_error_of([&r = ref, &e = est] {
              EvoOptions big;
              big.delta = 100;
              evo_rpe(r, e, big);
            }).find("--delta"),
            std::string::npos);
}

TEST(EvoMetrics, KittiFilesOfDifferentLengthsAreAnError) {
  Trajectory a = evo_data("KITTI_00_gt.txt"), b = evo_data("KITTI_00_ORB.txt");
  b.poses.pop_back();
  EvoOptions o;
  o.est_name = "est.txt";
  EXPECT_NE(evo_input_error_of([&] { evo_ape(a, b, o); }).find("est.txt: expected as many poses"),
            std::string::npos);
}

TEST(EvoFiles, PythonFloatReprMatchesPython) {
  const std::pair<double, const char*> cases[] = {{0.0, "0.0"},
                                                  {1.0, "1.0"},
                                                  {-2.5, "-2.5"},
                                                  {0.1, "0.1"},
                                                  {0.0001, "0.0001"},
                                                  {0.00001, "1e-05"},
                                                  {1.5e-7, "1.5e-07"},
                                                  {1e16, "1e+16"},
                                                  {1e15, "1000000000000000.0"},
                                                  {123456.789, "123456.789"},
                                                  {1.0 / 3.0, "0.3333333333333333"},
                                                  {1.2345e100, "1.2345e+100"},
                                                  {0.013469930480195395, "0.013469930480195395"}};
  for (const auto& [v, want] : cases) {
    EXPECT_EQ(io::format_python_float(v), want) << v;
  }
}

TEST(EvoFiles, NpyHeaderIsAlignedAndDataLittleEndian) {
  const std::string npy = io::format_npy_float64({1.0, 2.0, 3.0}, {3});
  ASSERT_EQ(npy.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
  const std::size_t header = static_cast<unsigned char>(npy[8]) |
                             (static_cast<std::size_t>(static_cast<unsigned char>(npy[9])) << 8);
  EXPECT_EQ((10 + header) % 64, 0u);
  EXPECT_EQ(npy.size(), 10 + header + 24);
  EXPECT_EQ(npy.substr(10, 58), "{'descr': '<f8', 'fortran_order': False, 'shape': (3,), } ");
  EXPECT_EQ(npy[10 + header - 1], '\n');
  double one = 0;
  std::memcpy(&one, npy.data() + 10 + header, 8);
  EXPECT_EQ(one, 1.0);  // this machine is little-endian, as the file
  EXPECT_NE(io::format_npy_float64(std::vector<double>(16, 0.0), {4, 4}).find("'shape': (4, 4)"),
            std::string::npos);
}

TEST(EvoFiles, ZipCrcAndLayout) {
  EXPECT_EQ(io::crc32_of("123456789"), 0xCBF43926ul);  // the CRC-32 check value
  const std::string zip = io::format_zip_stored({{"a.txt", "hello"}, {"b/c.json", "{}"}});
  EXPECT_EQ(zip.substr(0, 4), std::string("PK\x03\x04", 4));
  EXPECT_NE(zip.find("hello"), std::string::npos);
  EXPECT_EQ(zip.substr(zip.size() - 22, 4), std::string("PK\x05\x06", 4));
  EXPECT_EQ(static_cast<unsigned char>(zip[zip.size() - 12]), 2);  // two entries
}

TEST(EvoFiles, StatisticsBlockIsEvosPrettyStr) {
  EvoResult r;
  r.title = "APE w.r.t. translation part (m)\n(not aligned)";
  r.stats = error_statistics({1.0, 2.0});
  EXPECT_EQ(io::format_evo_statistics(r),
            "APE w.r.t. translation part (m)\n(not aligned)\n\n"
            "       max\t2.000000\n      mean\t1.500000\n    median\t1.500000\n"
            "       min\t1.000000\n      rmse\t1.581139\n       sse\t5.000000\n"
            "       std\t0.500000\n");
  EXPECT_EQ(io::python_json_string("a\"b\\\n\xc3\xa9\xff"), "\"a\\\"b\\\\\\n\\u00e9\\udcff\"");
}

TEST(EurocFiles, ReadByContentWithNanosecondStampsAndWFirst) {
  const std::string text =
      "#timestamp, p_RS_R_x [m], p_RS_R_y [m], p_RS_R_z [m], q_RS_w [], q_RS_x [], q_RS_y [], "
      "q_RS_z [], v_RS_R_x [m s^-1], v_RS_R_y [m s^-1], v_RS_R_z [m s^-1], b_w_RS_S_x [rad s^-1], "
      "b_w_RS_S_y [rad s^-1], b_w_RS_S_z [rad s^-1], b_a_RS_S_x [m s^-2], b_a_RS_S_y [m s^-2], "
      "b_a_RS_S_z [m s^-2]\n"
      "1403636579758555392,4.688319,-1.786938,0.783338,0.534108,-0.153029,-0.827383,-0.082152,"
      "-0.027876,0.033207,0.800006,-0.003172,0.021267,0.078502,-0.025266,0.136696,0.075593\n"
      "1403636579763555584,4.688177,-1.786770,0.787350,0.534640,-0.152990,-0.826976,-0.082863,"
      "-0.029272,0.033992,0.804161,-0.003172,0.021267,0.078502,-0.025266,0.136696,0.075593\n";
  const Trajectory t = io::parse_trajectory(text, "data.csv");
  ASSERT_EQ(t.poses.size(), 2u);
  EXPECT_TRUE(t.stamped);
  EXPECT_DOUBLE_EQ(t.poses[0].timestamp_s, 1403636579.0 + 0.758555392);
  EXPECT_NEAR(t.poses[1].timestamp_s - t.poses[0].timestamp_s, 0.005000192, 1e-6);
  EXPECT_DOUBLE_EQ(t.poses[0].position.x(), 4.688319);
  const Eigen::Quaterniond q =
      Eigen::Quaterniond(0.534108, -0.153029, -0.827383, -0.082152).normalized();
  EXPECT_NEAR(t.poses[0].orientation.w(), q.w(), 1e-15);
  EXPECT_NEAR(t.poses[0].orientation.x(), q.x(), 1e-15);
  // The 8-column form (leica0/vicon0 data.csv), header "#timestamp [ns],p_RS_R_x [m],...".
  const Trajectory eight = io::parse_trajectory(
      "#timestamp [ns],p_RS_R_x [m],p_RS_R_y [m],p_RS_R_z [m],q_RS_w [],q_RS_x [],q_RS_y [],q_RS_z "
      "[]\n1000000000,1,2,3,1,0,0,0\n2000000000,1,2,3,0,0,0,1\n",
      "v.csv");
  ASSERT_EQ(eight.poses.size(), 2u);
  EXPECT_DOUBLE_EQ(eight.poses[1].timestamp_s, 2.0);
  EXPECT_NEAR(std::fabs(eight.poses[1].orientation.z()), 1.0, 1e-15);
}

TEST(EurocFiles, BadFilesNameFileAndLine) {
  const std::string h =
      "#timestamp [ns],p_RS_R_x [m],p_RS_R_y [m],p_RS_R_z [m],q_RS_w [],q_RS_x [],"
      "q_RS_y [],q_RS_z []\n";
  const std::pair<std::string, std::string> cases[] = {
      {h + "1000,1,2,3,1,0,0,0\n1.5e9,1,2,3,1,0,0,0\n",
       "e.csv: line 3: expected a EuRoC time stamp"},
      {h + "1000,1,2,3,1,0,0\n", "e.csv: line 2: expected 8 EuRoC values"},
      {h + "1000,1,2,3,1,0,0,0\n2000,1,2,3,1,0,0,0,5\n", "e.csv: line 3: expected 8 values"},
      {h + "1000 1 2 3 1 0 0 0\n", "e.csv: line 2: expected comma-separated EuRoC values"},
      {h + "2000,1,2,3,1,0,0,0\n1000,1,2,3,1,0,0,0\n", "e.csv: line 3: expected increasing"},
      {h + "1000,1,2,3,0,0,0,0\n", "e.csv: line 2: expected a non-zero quaternion"},
      {h + "1000,1,x,3,1,0,0,0\n", "e.csv: line 2: expected a finite number, got 'x'"},
      {h + "-5,1,2,3,1,0,0,0\n", "e.csv: line 2: expected a EuRoC time stamp"},
      {h, "e.csv: line 1: expected at least one pose"},
  };
  for (const auto& [text, want] : cases) {
    EXPECT_NE(evo_input_error_of([&t = text] { io::parse_trajectory(t, "e.csv"); }).find(want),
              std::string::npos)
        << want
        << "\ngot: " << evo_input_error_of([&t = text] { io::parse_trajectory(t, "e.csv"); });
  }
}
