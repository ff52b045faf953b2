// The replay panel's model headless (no ImGui context, no window): loading with the command
// line's rules, gating by the workbench's table, re-gating on a new revision, recolouring, the
// statistics rows and a simulation folder read through core's SimulationFolder.
#include <gtest/gtest.h>

#include <gaittrust/curve.hpp>
#include <gaittrust/error.hpp>
#include <gaittrust/io/simulation_report_file.hpp>
#include <gaittrust/presets.hpp>

#include "../support/input_error_message.hpp"
#include "../support/scratch_files.hpp"
#include "gui/replay_model.hpp"

using namespace gaittrust;
using gui::ReplayColoring;
using gui::ReplayFiles;
using gui::ReplayModel;
using test_support::input_error_of;

namespace {

ReplayFiles fr1() {
  const std::string d = std::string(GAITTRUST_SOURCE_DIR) + "/tests/data/";
  ReplayFiles f;
  f.input = d + "freiburg1_xyz-rgbdslam.txt";
  f.phase_log = d + "freiburg1_xyz-phase.csv";
  f.groundtruth = d + "freiburg1_xyz-groundtruth.txt";
  return f;
}

TrustTable threshold_table(double deg) {
  const Gait g = *find_preset("sidewind");
  TrustRule rule;
  rule.threshold_deg = deg;
  return make_trust_table(compute_curve(g, rule.samples), rule, g.name);
}

}  // namespace

TEST(ReplayModel, GatesByTheTableAndRegatesOnlyOnANewRevision) {
  ReplayModel m;
  const TrustTable t10 = threshold_table(10.0), t25 = threshold_table(25.0);
  m.load(fr1(), ReplayColoring::phase, t10, 1.0);
  ASSERT_TRUE(m.loaded());
  std::size_t trusted = 0;
  for (double p : m.replay().phase) trusted += t10.evaluate(p) > 0.0;
  EXPECT_EQ(m.replay().filtered.poses.poses.size(), trusted);
  m.update(t10, 1, 1.0, ReplayColoring::phase);
  // The same revision with another table: no gating (the revision says nothing changed).
  m.update(t25, 1, 1.0, ReplayColoring::phase);
  EXPECT_EQ(m.replay().filtered.poses.poses.size(), trusted);
  m.update(t25, 2, 1.0, ReplayColoring::phase);
  EXPECT_GT(m.replay().filtered.poses.poses.size(), trusted);
  // One colour per pose on each side; trust colouring differs from phase colouring.
  const auto by_phase = m.colors_unfiltered();
  ASSERT_EQ(by_phase.size(), 788u);
  EXPECT_EQ(m.colors_filtered().size(), m.replay().filtered.poses.poses.size());
  m.update(t25, 2, 1.0, ReplayColoring::trust);
  EXPECT_NE(m.colors_unfiltered(), by_phase);
}

TEST(ReplayModel, StampsOnATrajectoryAreRejectedAsByTheCommandLine) {
  // Before the shared loader the workbench ignored the stamps file of a trajectory.
  ReplayModel m;
  ReplayFiles f = fr1();
  f.stamps = f.groundtruth;
  EXPECT_NE(input_error_of([&] {
              m.load(f, ReplayColoring::phase, threshold_table(10), 1.0);
            }).find("--stamps: expected a g2o graph"),
            std::string::npos);
  EXPECT_FALSE(m.loaded());
  f.stamps.clear();
  f.use_workbench_trust = false;  // and no table file named
  EXPECT_NE(input_error_of([&] {
              m.load(f, ReplayColoring::phase, threshold_table(10), 1.0);
            }).find("expected a trust table file"),
            std::string::npos);
}

TEST(ReplayModel, StatisticsListBothSidesWithTheirPairCounts) {
  ReplayModel m;
  m.load(fr1(), ReplayColoring::phase, threshold_table(10.0), 1.0);
  const auto st = m.statistics();
  ASSERT_GE(st.rows.size(), 5u);
  EXPECT_EQ(st.rows[0].name, "poses");
  EXPECT_EQ(st.rows[0].unfiltered, "788");
  EXPECT_EQ(st.rows[0].filtered, std::to_string(m.replay().filtered.poses.poses.size()));
  const auto& ate = st.rows[3];
  EXPECT_EQ(ate.name, "ATE rmse [pairs]");
  EXPECT_EQ(ate.unfiltered,
            "0.0135 m [" + std::to_string(m.replay().unfiltered.ate->summary.pairs) + "]");
  ASSERT_FALSE(st.notes.empty());
  EXPECT_EQ(st.notes[0].rfind("dropped ", 0), 0u);
  EXPECT_EQ(m.default_export_name(), "filtered.tum");
}

TEST(ReplayModel, OpensASimulationFolderWithItsMapsAndTheReportsErrors) {
  const auto dir = test_support::fresh_dir("replay_model_sim");
  const SimulationFolder folder{dir};
  auto write = [&](const std::filesystem::path& p, const std::string& text) {
    std::ofstream(p) << text;
  };
  std::string gt = "# timestamp tx ty tz qx qy qz qw\n", phase = "timestamp_s,phase\n";
  for (int i = 0; i < 10; ++i) {
    gt += std::to_string(i / 10.0) + " " + std::to_string(i / 10.0) + " 0 0 0 0 0 1\n";
    phase += std::to_string(i / 10.0) + "," + std::to_string(i / 10.0) + "\n";
  }
  SimulationReport report;
  report.filtered.map_rms_m = 0.015;
  write(folder.report(), io::format_simulation_report(report));
  write(folder.groundtruth(), gt);
  write(folder.phase_log(), phase);
  write(folder.trajectory(SimulationRun::unfiltered),
        "0 0 0 0 0 0 0 1\n0.1 0.1 0 0 0 0 0 1\n0.2 0.2 0 0 0 0 0 1\n");
  write(folder.trajectory(SimulationRun::filtered),
        "0.1 0.1 0 0 0 0 0 1\n0.2 0.2 0 0 0 0 0 1\n0.3 0.3 0 0 0 0 0 1\n");
  write(folder.map(SimulationRun::filtered),
        "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
        "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
        "end_header\n1 2 3 255 0 0\n4 5 6 0 255 0\n");
  ReplayModel m;
  ReplayFiles f;
  f.input = dir.string();
  f.use_phase_log = false;  // the folder's phase log is used all the same
  m.load(f, ReplayColoring::phase, threshold_table(10.0), 1.0);
  EXPECT_TRUE(m.is_simulation());
  EXPECT_EQ(m.files().phase_log, folder.phase_log().string());
  EXPECT_TRUE(m.files().use_phase_log);
  EXPECT_EQ(m.replay().filtered.poses.poses.size(), 3u);
  EXPECT_EQ(m.map_filtered().points.size(), 2u);
  EXPECT_EQ(m.map_filtered().colors[1], IM_COL32(0, 255, 0, 255));
  EXPECT_TRUE(m.map_unfiltered().points.empty());
  const auto st = m.statistics();
  EXPECT_EQ(st.rows.back().name, "map rms [points]");
  EXPECT_EQ(st.rows.back().filtered, "0.0150 m [2]");
  EXPECT_EQ(st.rows.back().unfiltered, "-");
  // A broken report: an InputError naming it and its key; the loaded replay stays.
  write(folder.report(), "{\"format\": \"gaittrust.simulation/1\"}\n");
  EXPECT_NE(input_error_of([&] {
              m.load(f, ReplayColoring::phase, threshold_table(10.0), 1.0);
            }).find("report.json: key gait"),
            std::string::npos);
  EXPECT_EQ(m.replay().filtered.poses.poses.size(), 3u);
}
