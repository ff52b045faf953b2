// evo's command forms as a script written for evo runs them: `gaittrust ape|ate|rpe
// tum|kitti|euroc REF EST [evo's options]`, evo's statistics block, the reference numbers of
// tests/data/README.md under evo's form and ours, EuRoC files wherever a trajectory is read, the
// figure, and one-line errors (exit 2) for bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gaittrust/io/trajectory_file.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../support/run_program.hpp"
#include "../support/shared_helpers.hpp"

namespace fs = std::filesystem;
using test_support::run;
using test_support::scratch;
using test_support::slurp;

using test_support::kTestData;

namespace {

const std::string kGt = kTestData + "freiburg1_xyz-groundtruth.txt";
const std::string kEst = kTestData + "freiburg1_xyz-rgbdslam.txt";

// The "name\tvalue" lines of evo's statistics block.
std::map<std::string, double> stats_of(const std::string& out) {
  std::map<std::string, double> s;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    const auto tab = line.find('\t');
    if (tab != std::string::npos) {
      s[line.substr(line.find_first_not_of(' '), tab - line.find_first_not_of(' '))] =
          std::stod(line.substr(tab + 1));
    }
  }
  return s;
}

// fr1/xyz ground truth rewritten as a EuRoC ground-truth CSV (ns stamps, w first, 17 columns).
std::string euroc_copy_of_groundtruth() {
  const auto path = scratch() / "fr1_gt_euroc.csv";
  if (fs::exists(path)) {
    return path.string();
  }
  std::ifstream in(kGt);
  std::ofstream out(path);
  out << "#timestamp, p_RS_R_x [m], p_RS_R_y [m], p_RS_R_z [m], q_RS_w [], q_RS_x [], q_RS_y [], "
         "q_RS_z [], v_RS_R_x [m s^-1], v_RS_R_y [m s^-1], v_RS_R_z [m s^-1], b_w_RS_S_x [rad "
         "s^-1], b_w_RS_S_y [rad s^-1], b_w_RS_S_z [rad s^-1], b_a_RS_S_x [m s^-2], b_a_RS_S_y [m "
         "s^-2], b_a_RS_S_z [m s^-2]\n";
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') {
      continue;
    }
    std::istringstream ls(line);
    std::string t, x, y, z, qx, qy, qz, qw;
    ls >> t >> x >> y >> z >> qx >> qy >> qz >> qw;
    // "1305031098.6659" -> nanoseconds, digit by digit (no double in between).
    const auto dot = t.find('.');
    std::string frac = dot == std::string::npos ? "" : t.substr(dot + 1);
    frac.resize(9, '0');
    out << t.substr(0, dot) << frac << ',' << x << ',' << y << ',' << z << ',' << qw << ',' << qx
        << ',' << qy << ',' << qz << ",0,0,0,0,0,0,0,0,0\n";
  }
  return path.string();
}

void expect_one_line_error(const test_support::RunResult& r, const std::string& part) {
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.rfind("gaittrust: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

}  // namespace

TEST(EvoCli, ApePrintsEvosBlockWithTheReferenceNumbers) {
  const auto r = run("ape tum " + kGt + " " + kEst + " -a");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("APE w.r.t. translation part (m)\n(with SE(3) Umeyama alignment)\n\n"
                        "       max\t0.0347",
                        0),
            0u)
      << r.out;
  const auto s = stats_of(r.out);
  ASSERT_EQ(s.size(), 7u) << r.out;
  EXPECT_NEAR(s.at("rmse"), 0.013470, 1e-6);
  EXPECT_NEAR(s.at("mean"), 0.012024, 1e-6);
  EXPECT_NEAR(s.at("median"), 0.011183, 1e-6);
  EXPECT_NEAR(s.at("max"), 0.034760, 1e-6);
  // evo's definitions: sse = n rmse^2, std^2 = rmse^2 - mean^2 (population), over 785 pairs.
  EXPECT_NEAR(s.at("sse"), 785 * s.at("rmse") * s.at("rmse"), 2e-5);
  EXPECT_NEAR(s.at("std"), std::sqrt(s.at("rmse") * s.at("rmse") - s.at("mean") * s.at("mean")),
              2e-6);
  EXPECT_EQ(r.out.substr(r.out.size() - 2), "\n\n");  // evo's logger adds a line after the block
}

TEST(EvoCli, AteInEvosFormIsEvosApe) {
  // The example: `gaittrust ate tum gt.txt est.txt -a -s` (exit 2 before).
  const auto r = run("ate tum " + kGt + " " + kEst + " -a -s");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("APE w.r.t. translation part (m)\n(with Sim(3) Umeyama alignment)\n", 0),
            0u);
  EXPECT_NEAR(stats_of(r.out).at("rmse"), 0.013389, 1e-6);
  EXPECT_EQ(run("ape tum " + kGt + " " + kEst + " -as").out, r.out);  // combined short flags
  // Without -a evo does not align: the raw offset between the frames, larger than aligned.
  const auto raw = run("ape tum " + kGt + " " + kEst);
  ASSERT_EQ(raw.code, 0) << raw.err;
  EXPECT_NE(raw.out.find("(not aligned)"), std::string::npos);
  EXPECT_GT(stats_of(raw.out).at("rmse"), 0.0135);
}

TEST(EvoCli, RpeInEvosFormUsesEvosDefaults) {
  const auto r = run("rpe tum " + kGt + " " + kEst + " -a");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("RPE w.r.t. translation part (m)\nfor delta = 1 (frames) using "
                        "consecutive pairs\n(with SE(3) Umeyama alignment)\n\n",
                        0),
            0u)
      << r.out;
  EXPECT_NEAR(stats_of(r.out).at("rmse"), 0.005764, 1e-6);
  const auto k =
      run("rpe kitti " + kTestData + "KITTI_00_gt.txt " + kTestData + "KITTI_00_ORB.txt");
  ASSERT_EQ(k.code, 0) << k.err;
  EXPECT_NEAR(stats_of(k.out).at("rmse"), 0.028120, 1e-6);
  const auto m = run("rpe tum " + kGt + " " + kEst + " --delta 0.1 --delta_unit m -r angle_deg");
  ASSERT_EQ(m.code, 0) << m.err;
  EXPECT_EQ(m.out.rfind("RPE w.r.t. rotation angle in degrees (deg)\nfor delta = 0.1 (m)", 0), 0u)
      << m.out;
}

TEST(EvoCli, KittiFormReproducesTheReferenceNumbers) {
  const auto r =
      run("ape kitti " + kTestData + "KITTI_00_gt.txt " + kTestData + "KITTI_00_ORB.txt -a");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto s = stats_of(r.out);
  EXPECT_NEAR(s.at("rmse"), 1.303450, 1e-6);
  EXPECT_NEAR(s.at("mean"), 1.156997, 1e-6);
  EXPECT_NEAR(s.at("median"), 1.065625, 1e-6);
  EXPECT_NEAR(s.at("max"), 3.587949, 1e-6);
}

TEST(EvoCli, OurOwnFormsKeepTheirDefaults) {
  // The TUM rule (< 0.02 s, unique pairs) and SE(3) by default: 786 pairs, not evo's 785.
  const auto r = run("ate --estimate " + kEst + " --groundtruth " + kGt);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("pairs"), 786);
  EXPECT_NEAR(j.at("rmse_m").get<double>(), 0.013473, 1e-6);
  const auto p = run("rpe --estimate " + kEst + " --groundtruth " + kGt);
  ASSERT_EQ(p.code, 0) << p.err;
  EXPECT_NEAR(nlohmann::json::parse(p.out).at("trans_rmse_m").get<double>(), 0.005759, 1e-6);
  expect_one_line_error(run("ate --groundtruth " + kGt), "--estimate is required");
  expect_one_line_error(run("rpe --estimate " + kEst), "--groundtruth is required");
}

TEST(EvoCli, EurocGroundTruthReadsInEveryForm) {
  const std::string euroc = euroc_copy_of_groundtruth();
  const auto tum = run("ape tum " + kGt + " " + kEst + " -a");
  const auto e = run("ape euroc " + euroc + " " + kEst + " -a");
  ASSERT_EQ(e.code, 0) << e.err;
  const auto st = stats_of(tum.out), se = stats_of(e.out);
  for (const auto& [name, v] : st) {
    EXPECT_NEAR(se.at(name), v, 1e-9) << name;
  }
  // Our own forms read it by content too.
  const auto ours = run("ate --estimate " + kEst + " --groundtruth " + euroc);
  ASSERT_EQ(ours.code, 0) << ours.err;
  EXPECT_EQ(nlohmann::json::parse(ours.out).at("pairs"), 786);
  EXPECT_NEAR(nlohmann::json::parse(ours.out).at("rmse_m").get<double>(), 0.013473, 1e-6);
  // And the tum form: evo's tum form names its files TUM, but a EuRoC file is told by content.
  EXPECT_EQ(run("rpe tum " + euroc + " " + kEst + " -a").code, 0);
}

TEST(EvoCli, BadInputIsOneLineExit2) {
  const auto bad = scratch() / "bad_euroc.csv";
  std::ofstream(bad) << "#timestamp [ns],p_RS_R_x [m],p_RS_R_y [m],p_RS_R_z [m],q_RS_w [],"
                        "q_RS_x [],q_RS_y [],q_RS_z []\n1403636579758555392,1,2,3,1,0,0,0\n"
                        "1403636579763555584,1,2,3,1,0,0\n";
  expect_one_line_error(run("ape euroc '" + bad.string() + "' " + kEst),
                        bad.string() + ": line 3: expected 8 values");
  expect_one_line_error(run("ate --estimate " + kEst + " --groundtruth '" + bad.string() + "'"),
                        bad.string() + ": line 3");
  expect_one_line_error(run("ape tum " + kGt + " " + kTestData + "KITTI_00_ORB.txt"),
                        "KITTI_00_ORB.txt: expected time stamps (TUM or EuRoC) for the tum form");
  expect_one_line_error(run("ape kitti " + kGt + " " + kEst), "for the kitti form");
  expect_one_line_error(run("ape tum " + kGt + " " + kEst + " -r trans"), "-r/--pose_relation");
  expect_one_line_error(run("ape tum " + kGt + " " + kEst + " --t_max_diff 1e-9"),
                        "expected matching time stamps");
  expect_one_line_error(run("ape tum " + kGt + " " + kEst + " -a --align_origin"), "excludes");
  expect_one_line_error(run("ape tum " + kGt + " " + kEst + " --plot f.pdf"), "expected a .png");
  expect_one_line_error(run("rpe tum " + kGt + " " + kEst + " --delta 1.5"), "--delta");
  expect_one_line_error(run("ape tum " + kGt + " " + kEst + " --save_results /nonexistent/r.zip"),
                        "/nonexistent");
  expect_one_line_error(run("ape tum " + kGt), "est_file is required");
  expect_one_line_error(run("ape tam " + kGt + " " + kEst), "'tam'");
}

TEST(EvoCli, PlotWritesAPngAndResultsAZipTogether) {
  const auto png = scratch() / "ape.png", zip = scratch() / "ape.zip";
  const auto r = run("ape tum " + kGt + " " + kEst + " -a --plot '" + png.string() +
                     "' --save_results '" + zip.string() + "' --silent");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  const std::string bytes = slurp(png);
  ASSERT_GT(bytes.size(), 1000u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  // Width and height from the IHDR chunk: 1600 x 800.
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned>(static_cast<unsigned char>(bytes[at])) << 24) |
           (static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 1])) << 16) |
           (static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 2])) << 8) |
           static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 3]));
  };
  EXPECT_EQ(be32(16), 1600u);
  EXPECT_EQ(be32(20), 800u);
  EXPECT_EQ(slurp(zip).substr(0, 4), std::string("PK\x03\x04", 4));
  // Same input, same zip bytes (fixed entry times).
  const auto again = scratch() / "ape2.zip";
  ASSERT_EQ(
      run("ape tum " + kGt + " " + kEst + " -a --silent --save_results '" + again.string() + "'")
          .code,
      0);
  EXPECT_EQ(slurp(again), slurp(zip));
  // KITTI 00: 4541 poses, more vertices than one 16-bit ImGui draw list holds (it aborted before).
  const auto k = scratch() / "kitti_rpe.png";
  const auto kr = run("rpe kitti " + kTestData + "KITTI_00_gt.txt " + kTestData +
                      "KITTI_00_ORB.txt -a --plot '" + k.string() + "' --silent");
  ASSERT_EQ(kr.code, 0) << kr.err;
  EXPECT_EQ(slurp(k).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}
