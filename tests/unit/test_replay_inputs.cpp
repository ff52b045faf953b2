// Replay inputs read once for the command line and the workbench (slam/replay_inputs.hpp), the
// simulation folder's report (io/simulation_report_file.hpp) and the metrics JSON both embed.
#include <gtest/gtest.h>

#include <gaittrust/error.hpp>
#include <gaittrust/io/metrics_json.hpp>
#include <gaittrust/io/replay_inputs.hpp>
#include <gaittrust/io/replay_report.hpp>
#include <gaittrust/io/simulation_report_file.hpp>
#include <nlohmann/json.hpp>

#include "../support/input_error_message.hpp"
#include "../support/scratch_files.hpp"

using namespace gaittrust;
using test_support::fresh_dir;
using test_support::input_error_of;

namespace {

std::string data_path(const std::string& name) {
  return std::string(GAITTRUST_SOURCE_DIR) + "/tests/data/" + name;
}

std::string write(const std::filesystem::path& dir, const std::string& name,
                  const std::string& text) {
  const auto p = dir / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

SimulationReport sample_report() {
  SimulationReport s;
  s.gait = "sidewind";
  s.direction = MotionDirection::sideways;
  s.speed_m_s = 0.05;
  s.duration_s = 2.0;
  s.fps = 15.0;
  s.seed = 4294967295u;
  s.width = 320;
  s.height = 240;
  s.exposure_s = 1.0 / 60.0;
  s.blur_subframes = 3;
  s.dwell_factor = 2.5;
  s.frames = 30;
  s.trusted_frames = 11;
  s.unfiltered.frames_used = 30;
  s.unfiltered.tracking_failures = 4;
  s.unfiltered.failure_reasons = {{"too few features", 3}, {"pnp failed", 1}};
  s.unfiltered.vertices = 26;
  s.unfiltered.edges = 25;
  s.unfiltered.ate = AteResult{26, 0.1, 0.09, 0.08, 0.3, 1.0};
  s.unfiltered.rpe = RpeResult{25, 0.01, 0.009, 0.05, 0.7};
  s.unfiltered.map_points = 1234;
  s.unfiltered.map_rms_m = 0.0125;
  s.filtered.frames_used = 11;  // tracked nothing: no metrics, no map
  s.filtered.tracking_failures = 11;
  return s;
}

}  // namespace

TEST(ReplayInputs, StampsOnATrajectoryAreAnErrorAsOnTheCommandLine) {
  ReplayPaths p;
  p.input = data_path("freiburg1_xyz-rgbdslam.txt");
  p.phase_log = data_path("freiburg1_xyz-phase.csv");
  p.stamps = data_path("freiburg1_xyz-groundtruth.txt");
  EXPECT_NE(input_error_of([&] { load_replay_inputs(p); }).find("--stamps"), std::string::npos);
  p.stamps.clear();
  const ReplayInputs in = load_replay_inputs(p);
  ASSERT_TRUE(in.source.trajectory.has_value());
  EXPECT_FALSE(in.source.graph.has_value());
  EXPECT_EQ(in.source.trajectory->poses.size(), 788u);
  EXPECT_FALSE(in.groundtruth.has_value());
  EXPECT_FALSE(in.trust.has_value());
}

TEST(ReplayInputs, KittiPosesTakeTheirTimesFromAStampsFile) {
  // Before, KITTI poses could not be replayed at all (no time stamps, and --stamps was refused
  // for anything but a graph), though the workbench's drop and menu offered them.
  const auto dir = fresh_dir("replay_inputs_kitti");
  ReplayPaths p;
  p.input = write(dir, "kitti.txt",
                  "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 1 0 1 0 0 0 0 1 0\n1 0 0 2 0 1 0 0 0 0 1 0\n");
  p.phase_source = ReplayPhaseSource::gait;
  const std::string no_times = input_error_of([&] { load_replay_inputs(p); });
  EXPECT_EQ(no_times.rfind(p.input + ": expected time stamps (TUM), got KITTI poses", 0), 0u)
      << no_times;
  EXPECT_NE(no_times.find("times.txt"), std::string::npos) << no_times;
  p.stamps = write(dir, "times.txt", "0.0\n0.1\n0.25\n");
  ReplayInputs in = load_replay_inputs(p);
  ASSERT_TRUE(in.source.trajectory.has_value());
  ASSERT_EQ(in.source.trajectory->poses.size(), 3u);
  EXPECT_TRUE(in.source.trajectory->stamped);
  EXPECT_EQ(in.source.trajectory->poses[2].timestamp_s, 0.25);
  EXPECT_EQ(in.source.trajectory->poses[2].position.x(), 2.0);
  // `row time` rows serve as well; the rows must be as many as the poses, the times increasing.
  p.stamps = write(dir, "rows.stamps", "0 5\n1 6\n2 7\n");
  in = load_replay_inputs(p);
  EXPECT_EQ(in.source.trajectory->poses[1].timestamp_s, 6.0);
  p.stamps = write(dir, "short.txt", "0.0\n0.1\n");
  EXPECT_NE(input_error_of([&] { load_replay_inputs(p); }).find("short.txt: line 2"),
            std::string::npos);
  p.stamps = write(dir, "long.txt", "0.0\n0.1\n0.2\n0.3\n");
  EXPECT_NE(input_error_of([&] { load_replay_inputs(p); }).find("long.txt: line 4"),
            std::string::npos);
  p.stamps = write(dir, "back.txt", "0.0\n0.2\n0.1\n");
  EXPECT_NE(input_error_of([&] { load_replay_inputs(p); }).find("back.txt: expected increasing"),
            std::string::npos);
  p.stamps = write(dir, "mixed.txt", "0.0\n1 0.2\n0.3\n");
  EXPECT_NE(input_error_of([&] { load_replay_inputs(p); }).find("mixed.txt: line 2"),
            std::string::npos);
}

TEST(ReplayInputs, WarningsOfTheInputAreReturnedForTheCallerToShow) {
  const auto dir = fresh_dir("replay_inputs_warnings");
  ReplayPaths p;
  p.input = write(dir, "t.tum", "1 0 0 0 0 0 0 1\n1 1 0 0 0 0 0 1\n2 2 0 0 0 0 0 1\n");
  p.phase_source = ReplayPhaseSource::gait;
  const ReplayInputs in = load_replay_inputs(p);
  ASSERT_EQ(in.warnings.size(), 1u);
  EXPECT_NE(in.warnings[0].find("t.tum: line 2"), std::string::npos) << in.warnings[0];
  EXPECT_EQ(in.source.trajectory->poses.size(), 2u);
}

TEST(ReplayInputs, GraphGetsStampsAndEveryFileIsCheckedByName) {
  const auto dir = fresh_dir("replay_inputs_graph");
  ReplayPaths p;
  p.input = write(dir, "g.g2o",
                  "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nEDGE_SE2 0 1 1 0 0 1 0 0 1 0 1\n");
  p.stamps = write(dir, "g.stamps", "0 10.0\n1 10.5\n");
  p.phase_source = ReplayPhaseSource::gait;
  p.gait = std::string(GAITTRUST_SOURCE_DIR) + "/assets/gaits/sidewind.gait.json";
  p.t0_s = 10.0;
  const ReplayInputs in = load_replay_inputs(p);
  ASSERT_TRUE(in.source.graph.has_value());
  EXPECT_EQ(in.source.stamps.at(1), 10.5);
  ASSERT_TRUE(in.gait_temporal_freq_rad_s.has_value());
  // The gait file's rate wins over the caller's; phase 0 at t0.
  const double omega = *in.gait_temporal_freq_rad_s;
  EXPECT_NEAR(*in.phase_at(99.0)(10.0 + 0.25 * 2 * 3.14159265358979323846 / omega), 0.25, 1e-9);
  // A vertex without a stamp, a KITTI ground truth, a missing phase log: InputErrors by name.
  ReplayPaths q = p;
  q.stamps = write(dir, "short.stamps", "0 10.0\n");
  EXPECT_NE(input_error_of([&] { load_replay_inputs(q); }).find("vertex 1"), std::string::npos);
  q = p;
  q.groundtruth = write(dir, "kitti.txt", "1 0 0 0 0 1 0 0 0 0 1 0\n");
  EXPECT_EQ(input_error_of([&] { load_replay_inputs(q); }).rfind(q.groundtruth, 0), 0u);
  q = p;
  q.phase_source = ReplayPhaseSource::phase_log;
  EXPECT_NE(input_error_of([&] { load_replay_inputs(q); }).find("expected a phase log"),
            std::string::npos);
}

TEST(MetricsJson, ObjectsHaveTheKeysOfAteAndRpeInOrder) {
  EXPECT_EQ(io::format_ate_json({3, 0.5, 0.25, 0.125, 1.0, 1.0}),
            R"({"pairs":3,"rmse_m":0.5,"mean_m":0.25,"median_m":0.125,"max_m":1.0,"scale":1.0})");
  EXPECT_EQ(io::format_rpe_json({2, 0.5, 0.25, 1.0, 2.0}),
            R"({"pairs":2,"trans_rmse_m":0.5,"trans_mean_m":0.25,"trans_max_m":1.0,)"
            R"("rot_rmse_deg":2.0})");
}

TEST(ReplayReport, EmbedsTheMetricsObjectsAndNullWithoutEnoughPairs) {
  Replay r;
  r.unfiltered.poses.poses.resize(4);
  r.unfiltered.ate = AteDetail{{4, 0.5, 0.25, 0.125, 1.0, 1.0}, {}, {}};
  r.unfiltered.rpe = RpeResult{3, 0.5, 0.25, 1.0, 2.0};
  const auto j = nlohmann::json::parse(io::format_replay_report(r, true));
  EXPECT_EQ(j["input"], "tum");
  EXPECT_EQ(j["before"]["vertices"], 4);
  EXPECT_EQ(j["ate"]["unfiltered"],
            nlohmann::json::parse(io::format_ate_json(r.unfiltered.ate->summary)));
  EXPECT_EQ(j["rpe"]["unfiltered"], nlohmann::json::parse(io::format_rpe_json(*r.unfiltered.rpe)));
  EXPECT_TRUE(j["ate"]["filtered"].is_null());
  EXPECT_FALSE(nlohmann::json::parse(io::format_replay_report(r, false)).contains("ate"));
}

TEST(SimulationReport, RoundTripsExactly) {
  const SimulationReport s = sample_report();
  const std::string text = io::format_simulation_report(s);
  const SimulationReport back = io::parse_simulation_report(text, "report.json");
  EXPECT_EQ(io::format_simulation_report(back), text);
  EXPECT_EQ(back.seed, 4294967295u);
  EXPECT_EQ(back.unfiltered.failure_reasons.at("pnp failed"), 1);
  ASSERT_TRUE(back.unfiltered.ate.has_value());
  EXPECT_EQ(back.unfiltered.ate->rmse_m, 0.1);
  EXPECT_FALSE(back.filtered.ate.has_value());
  EXPECT_FALSE(back.filtered.map_rms_m.has_value());
  // The schema the simulation tests read: ATE and RPE objects are those of `ate` and `rpe`.
  const auto j = nlohmann::json::parse(text);
  EXPECT_EQ(j["format"], "gaittrust.simulation/1");
  EXPECT_EQ(j["size"], nlohmann::json::parse("[320, 240]"));
  EXPECT_EQ(j["unfiltered"]["ate"], nlohmann::json::parse(io::format_ate_json(*s.unfiltered.ate)));
  EXPECT_TRUE(j["filtered"]["rpe"].is_null());
}

TEST(SimulationReport, BrokenReportIsAnInputErrorNamingFileAndKey) {
  auto j = nlohmann::ordered_json::parse(io::format_simulation_report(sample_report()));
  auto broken = [&](const std::function<void(nlohmann::ordered_json&)>& edit) {
    auto copy = j;
    edit(copy);
    return input_error_of([&] { io::parse_simulation_report(copy.dump(), "sim/report.json"); });
  };
  EXPECT_EQ(broken([](auto& d) { d.erase("fps"); }),
            "sim/report.json: key fps: expected this key, it is missing");
  EXPECT_EQ(broken([](auto& d) {
              d["unfiltered"]["ate"]["rmse_m"] = "x";
            }).rfind("sim/report.json: key unfiltered.ate.rmse_m: expected a number", 0),
            0u);
  EXPECT_EQ(broken([](auto& d) {
              d["filtered"]["frames_used"] = -1;
            }).rfind("sim/report.json: key filtered.frames_used: expected a count", 0),
            0u);
  EXPECT_EQ(broken([](auto& d) {
              d["format"] = "gaittrust.simulation/3";
            }).rfind("sim/report.json: key format:", 0),
            0u);
  EXPECT_EQ(broken([](auto& d) { d["size"] = {320}; }).rfind("sim/report.json: key size:", 0), 0u);
  EXPECT_EQ(
      broken([](auto& d) { d["direction"] = "up"; }).rfind("sim/report.json: key direction:", 0),
      0u);
  EXPECT_EQ(broken([](auto& d) {
              d["unfiltered"]["extra"] = 1;
            }).rfind("sim/report.json: key unfiltered.extra:", 0),
            0u);
  EXPECT_EQ(broken([](auto& d) {
              d["unfiltered"]["failure_reasons"]["x"] = 0.5;
            }).rfind("sim/report.json: key unfiltered.failure_reasons.x:", 0),
            0u);
  EXPECT_EQ(input_error_of([] {
              io::parse_simulation_report("{}", "r.json");
            }).rfind("r.json: key format", 0),
            0u);
  EXPECT_EQ(
      input_error_of([] { io::parse_simulation_report("{", "r.json"); }).rfind("r.json: line 1", 0),
      0u);
}

TEST(SimulationFolder, FileNamesOfTheFolder) {
  const SimulationFolder f{"out"};
  EXPECT_EQ(f.report(), std::filesystem::path("out/report.json"));
  EXPECT_EQ(f.trajectory(SimulationRun::filtered), std::filesystem::path("out/filtered.tum"));
  EXPECT_EQ(f.graph(SimulationRun::unfiltered), std::filesystem::path("out/unfiltered.g2o"));
  EXPECT_EQ(f.map(SimulationRun::unfiltered), std::filesystem::path("out/unfiltered.ply"));
  EXPECT_EQ(f.phase_log(), std::filesystem::path("out/phase.csv"));
  EXPECT_EQ(f.groundtruth(), std::filesystem::path("out/groundtruth.tum"));
  EXPECT_NE(input_error_of([] {
              load_simulation_inputs(SimulationFolder{fresh_dir("empty_sim")});
            }).find("expected a simulation folder"),
            std::string::npos);
}

namespace {

// A small simulation folder of good files: 4 frames of ground truth and phase, an unfiltered run
// of 3 poses (0.1, 0.2, 0.3 s) with a map of 2 points, an empty filtered map.
std::filesystem::path good_simulation_folder(const std::string& name) {
  const auto dir = fresh_dir(name);
  write(dir, "report.json", io::format_simulation_report(sample_report()));
  std::string gt, phase = "timestamp_s,phase\n";
  for (int i = 0; i < 4; ++i) {
    gt += std::to_string(i / 10.0) + " " + std::to_string(i) + " 0 0 0 0 0 1\n";
    phase += std::to_string(i / 10.0) + "," + std::to_string(i / 8.0) + "\n";
  }
  write(dir, "groundtruth.tum", gt);
  write(dir, "phase.csv", phase);
  write(dir, "unfiltered.tum", "0.1 1 0 0 0 0 0 1\n0.2 2 0 0 0 0 0 1\n0.3 3 0 0 0 0 0 1\n");
  const std::string ply_header =
      "ply\nformat ascii 1.0\nelement vertex N\nproperty float x\nproperty float y\n"
      "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
      "end_header\n";
  auto ply = [&](int n, const std::string& rows) {
    std::string h = ply_header;
    h.replace(h.find('N'), 1, std::to_string(n));
    return h + rows;
  };
  write(dir, "unfiltered.ply", ply(2, "0 0 1 10 20 30\n0 1 1 10 20 30\n"));
  write(dir, "filtered.ply", ply(0, ""));
  return dir;
}

std::string folder_error(const std::filesystem::path& dir) {
  return input_error_of([&] { load_simulation_inputs(SimulationFolder{dir}); });
}

}  // namespace

TEST(SimulationFolder, RunsAndGroundTruthNeedTimeStampsAndABrokenReportIsNamed) {
  namespace fs = std::filesystem;
  const auto dir = good_simulation_folder("sim_consistent");
  const SimulationReplayInputs in = load_simulation_inputs(SimulationFolder{dir});
  EXPECT_EQ(in.unfiltered.poses.size(), 3u);
  EXPECT_TRUE(in.filtered.poses.empty());
  EXPECT_EQ(in.unfiltered_map.positions.size(), 2u);
  EXPECT_EQ(in.groundtruth.poses.size(), 4u);

  // A KITTI file under a TUM name: the review needs time stamps to pair poses with phases.
  auto d = good_simulation_folder("sim_kitti_run");
  write(d, "unfiltered.tum",
        "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 1 0 1 0 0 0 0 1 0\n1 0 0 2 0 1 0 0 0 0 1 0\n");
  EXPECT_EQ(folder_error(d),
            (d / "unfiltered.tum").string() + ": expected time stamps (TUM), got KITTI poses");
  d = good_simulation_folder("sim_kitti_truth");
  write(d, "groundtruth.tum",
        "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 1 0 1 0 0 0 0 1 0\n1 0 0 2 0 1 0 0 0 0 1 0\n"
        "1 0 0 3 0 1 0 0 0 0 1 0\n");
  EXPECT_EQ(folder_error(d).rfind((d / "groundtruth.tum").string() + ": expected time stamps", 0),
            0u);

  // A broken report: cut short, or a folder in its place; each names the report.
  d = good_simulation_folder("sim_cut_report");
  const std::string report = test_support::slurp(d / "report.json");
  write(d, "report.json", report.substr(0, report.size() / 2));
  EXPECT_EQ(folder_error(d).rfind((d / "report.json").string() + ": line ", 0), 0u)
      << folder_error(d);
  d = good_simulation_folder("sim_report_folder");
  fs::remove(d / "report.json");
  fs::create_directory(d / "report.json");
  EXPECT_EQ(folder_error(d).rfind((d / "report.json").string() + ": ", 0), 0u) << folder_error(d);
}

// The one entry point of the command line and the workbench: a simulation folder opens as one (its
// runs, and its phase log and ground truth as the inputs), a folder without a report is an error
// naming it, a file is read as a trajectory.
TEST(ReplayInputs, OpenReplayTellsASimulationFolderFromAFile) {
  const auto dir = good_simulation_folder("sim_open");
  ReplayPaths paths;
  paths.input = dir.string();
  EXPECT_TRUE(is_simulation_folder(paths.input));
  const OpenedReplay folder = open_replay(paths);
  ASSERT_TRUE(folder.simulation);
  EXPECT_EQ(folder.simulation->unfiltered.poses.size(), 3u);
  EXPECT_EQ(folder.simulation->unfiltered_map.positions.size(), 2u);
  ASSERT_TRUE(folder.inputs.phase_log);
  ASSERT_TRUE(folder.inputs.groundtruth);
  EXPECT_EQ(folder.inputs.groundtruth->poses.size(), 4u);
  EXPECT_FALSE(folder.inputs.trust);
  EXPECT_FALSE(folder.inputs.source.trajectory || folder.inputs.source.graph);

  const auto empty = fresh_dir("sim_open_empty");
  paths.input = empty.string();
  EXPECT_EQ(input_error_of([&] { open_replay(paths); }),
            empty.string() + ": expected a simulation folder (one with a report.json)");

  paths.input = (dir / "unfiltered.tum").string();
  paths.phase_log = (dir / "phase.csv").string();
  EXPECT_FALSE(is_simulation_folder(paths.input));
  const OpenedReplay file = open_replay(paths);
  EXPECT_FALSE(file.simulation);
  ASSERT_TRUE(file.inputs.source.trajectory);
  EXPECT_EQ(file.inputs.source.trajectory->poses.size(), 3u);
}

TEST(SimulationReport, NumbersTheSimulationCannotHaveWrittenAreRefused) {
  auto j = nlohmann::ordered_json::parse(io::format_simulation_report(sample_report()));
  auto broken = [&](const std::function<void(nlohmann::ordered_json&)>& edit) {
    auto copy = j;
    edit(copy);
    return input_error_of([&] { io::parse_simulation_report(copy.dump(), "r.json"); });
  };
  EXPECT_EQ(broken([](auto& d) { d["speed_m_s"] = 1e300; }),
            "r.json: key speed_m_s: expected a number in [0, 2], got 1e+300");
  EXPECT_EQ(broken([](auto& d) { d["fps"] = 0; }).rfind("r.json: key fps: expected a number", 0),
            0u);
  EXPECT_EQ(broken([](auto& d) { d["duration_s"] = -1; }).rfind("r.json: key duration_s:", 0), 0u);
  EXPECT_EQ(broken([](auto& d) { d["exposure_s"] = 5; }).rfind("r.json: key exposure_s:", 0), 0u);
  EXPECT_EQ(broken([](auto& d) { d["dwell_factor"] = 0.5; }).rfind("r.json: key dwell_factor:", 0),
            0u);
  EXPECT_EQ(broken([](auto& d) { d["trusted_frames"] = 31; }),
            "r.json: key trusted_frames: expected at most frames (30), got 31");
  EXPECT_EQ(broken([](auto& d) {
              d["filtered"]["frames_used"] = d["filtered"]["tracking_failures"] = 12;
            }).rfind("r.json: key filtered.frames_used: expected trusted_frames (11), got 12", 0),
            0u);
  EXPECT_EQ(
      broken([](auto& d) {
        d["unfiltered"]["vertices"] = 27;
      }).rfind("r.json: key unfiltered.vertices: expected frames_used - tracking_failures (26", 0),
      0u);
  EXPECT_EQ(broken([](auto& d) {
              d["unfiltered"]["tracking_failures"] = 31;
            }).rfind("r.json: key unfiltered.tracking_failures: expected at most frames_used", 0),
            0u);
}
