// The simulated Kinect experiment as a user runs it: short runs of `gaittrust simulate`
// under Xvfb, checked against `gaittrust ate` and `rpe` on the files it wrote.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gaittrust/io/g2o_file.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/io/phase_log_file.hpp>
#include <gaittrust/io/simulation_report_file.hpp>
#include <gaittrust/io/timing_file.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/sim/motion_model.hpp>
#include <gaittrust/slam/graph_algebra.hpp>
#include <gaittrust/slam/graph_optimizer.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../support/run_program.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using test_support::scratch;
using test_support::slurp;

// Exit code; stdout then stderr into *out (for the failure message or the JSON).
int run(const std::string& args, std::string* out = nullptr) {
  const auto r = test_support::run(args);
  if (out) *out = r.out + r.err;
  return r.code;
}

// A short run: 2 s at 15 fps, 320x240, 3 sub-frames, slowed gait (the suite's short version).
fs::path simulate(const std::string& gait, const std::string& name, const std::string& extra) {
  const fs::path out = scratch() / name;
  std::string log;
  const int code =
      run("simulate --gait '" + gait + "' " + extra +
              " --duration 2 --fps 15 --size 320x240 --subframes 3 --out '" + out.string() + "'",
          &log);
  EXPECT_EQ(code, 0) << log;
  return out;
}

std::string preset_file(const std::string& name) {
  return std::string(GAITTRUST_SOURCE_DIR) + "/assets/gaits/" + name + ".gait.json";
}

}  // namespace

TEST(Simulate, ReportMatchesAteAndRpeOnTheWrittenFiles) {
  const fs::path dir =
      simulate(preset_file("slither"), "slither", "--threshold-deg 10 --cycles-per-s 0.25");
  const json report = json::parse(slurp(dir / "report.json"));
  // What the simulator writes is what core's strict reader reads, key for key.
  EXPECT_EQ(gaittrust::io::format_simulation_report(
                gaittrust::io::read_simulation_report((dir / "report.json").string())),
            slurp(dir / "report.json"));
  EXPECT_EQ(report["frames"], 30);
  for (const char* name :
       {"groundtruth.tum", "phase.csv", "unfiltered.tum", "unfiltered.g2o", "unfiltered.ply",
        "filtered.ply", "report.json", "unfiltered_optimized.tum", "unfiltered_optimized.g2o",
        "unfiltered_optimized.ply"})
    EXPECT_TRUE(fs::exists(dir / name)) << name;
  for (const std::string run_name : {"unfiltered", "filtered"}) {
    const json& r = report[run_name];
    ASSERT_FALSE(r["ate"].is_null()) << run_name;
    std::string ate, rpe;
    const std::string files = "--estimate '" + (dir / (run_name + ".tum")).string() +
                              "' --groundtruth '" + (dir / "groundtruth.tum").string() + "'";
    ASSERT_EQ(run("ate " + files, &ate), 0) << ate;
    ASSERT_EQ(run("rpe " + files, &rpe), 0) << rpe;
    EXPECT_EQ(json::parse(ate), r["ate"]) << run_name;  // exactly the same numbers
    EXPECT_EQ(json::parse(rpe), r["rpe"]) << run_name;
    // The optimised run: its .tum measured by the programs, its graph optimised by `graph
    // optimize` with the same kernel from the file as written gives the same chi2.
    const json& o = r["optimized"];
    const std::string optimized = "--estimate '" + (dir / (run_name + "_optimized.tum")).string() +
                                  "' --groundtruth '" + (dir / "groundtruth.tum").string() + "'";
    ASSERT_EQ(run("ate " + optimized, &ate), 0) << ate;
    ASSERT_EQ(run("rpe " + optimized, &rpe), 0) << rpe;
    EXPECT_EQ(json::parse(ate), o["ate"]) << run_name;
    EXPECT_EQ(json::parse(rpe), o["rpe"]) << run_name;
    std::string opt;
    const fs::path opt_report = scratch() / ("opt_" + run_name + ".json");
    ASSERT_EQ(run("graph optimize '" + (dir / (run_name + ".g2o")).string() +
                      "' --robust cauchy --robust-width 3.55 --out '" +
                      (scratch() / "opt.g2o").string() + "' --report '" + opt_report.string() + "'",
                  &opt),
              0)
        << opt;
    const json cli = json::parse(slurp(opt_report));
    EXPECT_EQ(cli["chi2_initial"], o["chi2_initial"]) << run_name;
    EXPECT_NEAR(cli["chi2_final"].get<double>(), o["chi2_final"].get<double>(),
                1e-6 * o["chi2_final"].get<double>())
        << run_name;
    EXPECT_EQ(r["edges"].get<long long>(),
              r["edges_by_kind"]["odometry"].get<long long>() +
                  r["edges_by_kind"]["recent_keyframe"].get<long long>() +
                  r["edges_by_kind"]["loop_closure"].get<long long>());
    EXPECT_EQ(r["vertices"].get<long long>() + r["tracking_failures"].get<long long>(),
              r["frames_used"].get<long long>());
    EXPECT_GT(r["map_points"].get<long long>(), 100);
    EXPECT_LT(r["map_rms_m"].get<double>(), 0.5);
  }
  EXPECT_EQ(report["unfiltered"]["frames_used"], 30);
  EXPECT_EQ(report["filtered"]["frames_used"], report["trusted_frames"]);
  EXPECT_LT(report["trusted_frames"].get<int>(), 30);
}

TEST(Simulate, SameSeedSameOutput) {
  const std::string args = "--threshold-deg 10 --cycles-per-s 0.25 --seed 7";
  const fs::path a = simulate(preset_file("slither"), "seed_a", args);
  const fs::path b = simulate(preset_file("slither"), "seed_b", args);
  for (const char* name : {"report.json", "unfiltered.tum", "filtered.g2o", "groundtruth.tum",
                           "unfiltered_optimized.g2o", "filtered_optimized.ply"})
    EXPECT_EQ(slurp(a / name), slurp(b / name)) << name;
}

namespace {

// The chi2 of each edge of a run's graph at the true poses (vertex ids are frames, and the
// ground truth has every frame): the information model is calibrated when most edges' chi2 is
// that of 6 degrees of freedom (median 5.3).
std::vector<double> chi2_at_truth(const fs::path& dir, const std::string& run_name) {
  const gaittrust::PoseGraph g = gaittrust::io::read_g2o_file((dir / (run_name + ".g2o")).string());
  const gaittrust::Trajectory truth =
      gaittrust::io::read_trajectory_file((dir / "groundtruth.tum").string());
  auto truth_of = [&](long long id) {
    const auto& p = truth.poses.at(static_cast<std::size_t>(id));
    Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
    x.linear() = p.orientation.toRotationMatrix();
    x.translation() = p.position;
    return gaittrust::g2o_pose_of(x, 3);
  };
  std::vector<double> chi2;
  for (const auto& e : g.edges) {
    const auto err = gaittrust::g2o_edge_error(e, truth_of(e.from), truth_of(e.to), 3);
    const Eigen::Map<const Eigen::VectorXd> v(err.data(), 6);
    chi2.push_back(v.dot(gaittrust::information_of(e, 3) * v));
  }
  std::sort(chi2.begin(), chi2.end());
  return chi2;
}

}  // namespace

TEST(Simulate, ACyclicGaitClosesLoopsAndTheOptimisedGraphBeatsTheOdometry) {
  // Slither at 1 cycle/s for 2 s, unblurred: the head swings through the same views every cycle,
  // so frames match keyframes of the cycle before (loop closures, edges spanning a cycle of 15
  // frames or more); the odometry drifts (tens of centimetres), the optimised graph does not.
  const fs::path dir = simulate(preset_file("slither"), "cyclic",
                                "--threshold-deg 10 --cycles-per-s 1 --exposure-s 0");
  const gaittrust::SimulationReport r =
      gaittrust::io::read_simulation_report((dir / "report.json").string());
  const gaittrust::SimulationRunReport& u = r.unfiltered;
  ASSERT_TRUE(u.edges_by_kind && u.optimized && u.ate && u.optimized->ate);
  EXPECT_GT(u.edges_by_kind->loop_closure, 5);
  EXPECT_EQ(u.edges_by_kind->odometry, u.vertices - 1);
  long long spanning_a_cycle = 0;
  for (const auto& e : gaittrust::io::read_g2o_file((dir / "unfiltered.g2o").string()).edges)
    spanning_a_cycle += e.to - e.from >= 15;
  EXPECT_GT(spanning_a_cycle, 0);
  const gaittrust::SimulationOptimizedRun& o = *u.optimized;
  EXPECT_TRUE(std::isfinite(o.chi2_final) && std::isfinite(o.ate->rmse_m) &&
              std::isfinite(o.rpe->trans_rmse_m) && std::isfinite(*o.map_rms_m));
  EXPECT_LE(o.chi2_final, o.chi2_initial);
  EXPECT_GT(o.iterations, 0);
  EXPECT_LT(o.ate->rmse_m, u.ate->rmse_m);  // loop closures undo the drift
  EXPECT_LT(*o.map_rms_m, *u.map_rms_m);
  EXPECT_LT(o.outlier_edges, u.edges / 4);
  // The information model: the median edge's chi2 at the true poses is that of 6 dof.
  const std::vector<double> chi2 = chi2_at_truth(dir, "unfiltered");
  const double median = chi2[chi2.size() / 2];
  EXPECT_GT(median, 2.0);
  EXPECT_LT(median, 12.0);
}

TEST(Simulate, StraightSlowUnblurredRunTracksWithSmallError) {
  // A straight snake pushed forward at 5 cm/s, no motion blur: every frame tracks, the ATE is a
  // few centimetres at most (the odometry is real: rendered images, features, RANSAC).
  gaittrust::Gait g = *gaittrust::find_preset("slither");
  g.name = "straight";
  g.lateral.amplitude_rad = g.dorsal.amplitude_rad = 0.0;
  const std::string gait = (scratch() / "straight.gait.json").string();
  gaittrust::io::write_gait_file(gait, g);
  const fs::path dir = simulate(gait, "straight", "--threshold-deg 10 --exposure-s 0");
  const json r = json::parse(slurp(dir / "report.json"))["unfiltered"];
  EXPECT_EQ(r["tracking_failures"], 0);
  EXPECT_LT(r["ate"]["rmse_m"].get<double>(), 0.03);
  EXPECT_LT(r["map_rms_m"].get<double>(), 0.05);
}

TEST(Simulate, CameraSwingingAwayFromTheWallFailsToTrackWhileTrustedFramesFareBetter) {
  // Sidewinding's head sweeps up to 100 degrees off the body axis: looking away from the wall
  // most frames have too few features, so the unfiltered run loses track on most of them; the
  // trusted frames (within 20 degrees) fare better: the filtered run, fed only those, fails on a
  // smaller share of its frames. The report is read with core's strict reader.
  const fs::path dir =
      simulate(preset_file("sidewind"), "sidewind", "--threshold-deg 20 --cycles-per-s 0.25");
  const gaittrust::SimulationReport r =
      gaittrust::io::read_simulation_report((dir / "report.json").string());
  const auto share = [](const gaittrust::SimulationRunReport& run) {
    return static_cast<double>(run.tracking_failures) / static_cast<double>(run.frames_used);
  };
  EXPECT_GT(share(r.unfiltered), 0.3);
  EXPECT_GT(r.unfiltered.failure_reasons.count("too few features"), 0u);
  ASSERT_EQ(r.filtered.frames_used, r.trusted_frames);
  ASSERT_GE(r.filtered.frames_used, 3);  // enough trusted frames for the comparison to mean much
  EXPECT_LT(share(r.filtered), 0.5 * share(r.unfiltered));
  EXPECT_GT(r.filtered.vertices, 0);
}

TEST(Simulate, BadOptionsAreExitTwoWithTheReason) {
  std::string out;
  EXPECT_EQ(run("simulate --gait '" + preset_file("slither") + "' --out x", &out), 2);
  EXPECT_NE(out.find("--trust F or --threshold-deg T"), std::string::npos) << out;
  EXPECT_EQ(run("simulate --gait '" + preset_file("slither") +
                    "' --threshold-deg 10 --direction up --out x",
                &out),
            2);
  EXPECT_NE(out.find("--direction"), std::string::npos) << out;
  EXPECT_EQ(run("simulate --gait '" + preset_file("slither") +
                    "' --threshold-deg 10 --subframes 4 --out x",
                &out),
            2);
  const std::string bad_scene = (scratch() / "bad.scene.json").string();
  std::ofstream(bad_scene) << "{\"format\": \"gaittrust.scene/1\", \"wall\": {\"height_m\": -1}}";
  EXPECT_EQ(run("simulate --gait '" + preset_file("slither") + "' --threshold-deg 10 --scene '" +
                    bad_scene + "' --out x",
                &out),
            2);
  EXPECT_NE(out.find("wall.height_m"), std::string::npos) << out;
}

namespace {

// The shortest run that still tracks: 1 s at 10 fps, 320x240, no blur.
std::string quick(const std::string& extra, const fs::path& out) {
  return "simulate --gait '" + preset_file("slither") + "' " + extra +
         " --cycles-per-s 0.25 --duration 1 --fps 10 --size 320x240 --subframes 1 --out '" +
         out.string() + "'";
}

// Every file of a folder tree with its contents, and any staged folder left beside it.
std::map<std::string, std::string> contents(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    m[fs::relative(e.path(), dir).string()] = e.is_regular_file() ? slurp(e.path()) : "(folder)";
  }
  for (const auto& e : fs::directory_iterator(dir.parent_path())) {
    if (e.path().filename().string().rfind(dir.filename().string() + ".tmp.", 0) == 0) {
      m["(left beside) " + e.path().filename().string()] = "";
    }
  }
  return m;
}

}  // namespace

TEST(Simulate, TheFolderIsReplacedWholeSoNoStaleFileOrHalfWriteIsSeen) {
  const fs::path parent = scratch() / "replace";
  fs::remove_all(parent);
  fs::create_directories(parent);
  const fs::path dir = parent / "D";
  std::string log;
  ASSERT_EQ(run(quick("--threshold-deg 90", dir), &log), 0) << log;
  ASSERT_TRUE(fs::exists(dir / "filtered.tum"));
  // A run that tracks nothing filtered leaves no filtered.tum of the run before.
  ASSERT_EQ(run(quick("--threshold-deg 0", dir), &log), 0) << log;
  const auto report = gaittrust::io::read_simulation_report((dir / "report.json").string());
  EXPECT_EQ(report.filtered.vertices, 0);
  EXPECT_FALSE(fs::exists(dir / "filtered.tum"));
  EXPECT_FALSE(fs::exists(dir / "filtered.g2o"));
  const auto before = contents(dir);
  EXPECT_EQ(before.count("unfiltered.tum"), 1u);
  // A write that fails after two files leaves the folder as it was, and nothing beside it.
  const auto r =
      test_support::run_program("env", "GAITTRUST_FAIL_OUTPUT_AFTER=2 '" GAITTRUST_CLI "' " +
                                           quick("--threshold-deg 90", dir));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("injected failure"), std::string::npos) << r.err;
  EXPECT_EQ(contents(dir), before);
}

TEST(Simulate, AFolderItMustNotReplaceIsRefusedBeforeAnyWork) {
  const fs::path parent = scratch() / "refuse";
  fs::remove_all(parent);
  fs::create_directories(parent / "old" / "report.json");  // a folder where the report goes
  std::ofstream(parent / "old" / "groundtruth.tum") << "mine\n";
  fs::create_directories(parent / "notes");
  std::ofstream(parent / "notes" / "notes.txt") << "mine\n";
  std::ofstream(parent / "file") << "mine\n";
  for (const char* name : {"old", "notes"}) {
    const fs::path out = parent / name;
    const auto before = contents(out);
    std::string log;
    EXPECT_EQ(run(quick("--threshold-deg 10", out), &log), 2) << name;
    EXPECT_NE(log.find("cannot write " + out.string() + ": "), std::string::npos) << log;
    EXPECT_EQ(contents(out), before) << name;
  }
  std::string log;
  EXPECT_EQ(run(quick("--threshold-deg 10", parent / "file"), &log), 2);
  EXPECT_NE(log.find("it exists and is not a folder"), std::string::npos) << log;
  EXPECT_EQ(slurp(parent / "file"), "mine\n");
  // No frame at all would write a ground truth no reader takes: refused, nothing made.
  EXPECT_EQ(run("simulate --gait '" + preset_file("slither") +
                    "' --threshold-deg 10 --duration 0.1 --fps 1 --out '" +
                    (parent / "none").string() + "'",
                &log),
            2);
  EXPECT_NE(log.find("--duration: expected at least one frame"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(parent / "none"));
}

TEST(Simulate, StrideMotionUnderATimingTableMovesByThePhase) {
  // A timing table slows slither where the head points along the travel; with --motion stride
  // the ground truth is the motion model's with the same settings, the phase log is the table's
  // phase, and the report says how it moved.
  const std::string gait = preset_file("slither");
  const fs::path table = scratch() / "slither.timing.json";
  std::string log;
  ASSERT_EQ(run("timing --gait '" + gait +
                    "' --threshold-deg 10 --max-speed-deg-s 15 --cycles-per-s 0.5 --out '" +
                    table.string() + "'",
                &log),
            0)
      << log;
  const fs::path out = scratch() / "stride_timing";
  ASSERT_EQ(
      run("simulate --gait '" + gait +
              "' --threshold-deg 10 --motion stride --stride-m 0.1 "
              "--timing '" +
              table.string() + "' --duration 1 --fps 10 --size 320x240 --subframes 1 --out '" +
              out.string() + "'",
          &log),
      0)
      << log;
  const gaittrust::TimingTable t = gaittrust::io::read_timing_file(table.string());
  gaittrust::MotionSettings s;
  s.kind = gaittrust::MotionKind::stride;
  s.stride_m = 0.1;
  s.timing = t;
  const gaittrust::MotionModel m(*gaittrust::find_preset("slither"), s);
  const auto truth = gaittrust::io::read_trajectory_file((out / "groundtruth.tum").string());
  ASSERT_EQ(truth.poses.size(), 10u);
  for (const auto& p : truth.poses) {
    EXPECT_TRUE(p.position.isApprox(m.world_from_camera(p.timestamp_s).translation(), 1e-12))
        << p.timestamp_s;
  }
  const auto phases = gaittrust::io::read_phase_log((out / "phase.csv").string());
  for (std::size_t k = 0; k < phases.timestamp_s.size(); ++k) {
    EXPECT_EQ(*phases.phase_at(phases.timestamp_s[k]), t.phase_at(phases.timestamp_s[k]));
  }
  const auto report = gaittrust::io::read_simulation_report((out / "report.json").string());
  EXPECT_EQ(report.motion, gaittrust::MotionKind::stride);
  EXPECT_EQ(report.stride_m, 0.1);
  ASSERT_TRUE(report.timing_cycle_time_s);
  EXPECT_EQ(*report.timing_cycle_time_s, t.cycle_time_s);
  EXPECT_EQ(gaittrust::io::format_simulation_report(report), slurp(out / "report.json"));
  // A constant-motion report has none of these keys.
  const std::string plain =
      slurp(simulate(gait, "plain_constant", "--threshold-deg 10") / "report.json");
  EXPECT_EQ(plain.find("\"motion\""), std::string::npos);
  EXPECT_EQ(plain.find("timing_cycle_time_s"), std::string::npos);
}

TEST(Simulate, MotionOptionsAreCheckedBeforeAnyWork) {
  const std::string base = "simulate --gait '" + preset_file("slither") + "' --threshold-deg 10 ";
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"--motion walk", "--motion: expected constant, stride or physics, got 'walk'"},
      {"--motion stride --speed-m-s 0.1", "--speed-m-s: expected no --speed-m-s with --motion"},
      {"--stride-m 0.1", "--stride-m: expected --motion stride with --stride-m"},
      {"--motion stride --stride-m 3", "--stride-m"},
      {"--timing x.json --dwell 2", "excludes"},
      {"--timing x.json --cycles-per-s 2", "excludes"},
      {"--timing /nonexistent/t.json", "/nonexistent/t.json"},
  };
  for (const auto& [args, expected] : bad) {
    std::string out;
    EXPECT_EQ(run(base + args + " --out '" + (scratch() / "never").string() + "'", &out), 2)
        << args;
    EXPECT_NE(out.find(expected), std::string::npos) << args << " -> " << out;
  }
  EXPECT_FALSE(fs::exists(scratch() / "never"));
}

// README's `simulate ... --out sim/`: the folder sim, new and then replaced, slash or not (it was
// "its folder sim does not exist", and with sim there "exchange: Invalid argument" after the run).
TEST(Simulate, AnOutputFolderWithATrailingSlashIsThatFolder) {
  const fs::path parent = scratch() / "slash";
  fs::remove_all(parent);
  fs::create_directories(parent);
  std::string log;
  for (const std::string given : {"sim/", "sim//"}) {
    ASSERT_EQ(run(quick("--threshold-deg 90", parent / given), &log), 0) << given << log;
    EXPECT_TRUE(fs::is_regular_file(parent / "sim" / "report.json")) << given;
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(parent), {}), 1) << "nothing beside sim";
  EXPECT_NE(log.find("wrote " + (parent / "sim" / "report.json").string()), std::string::npos)
      << log;
}
