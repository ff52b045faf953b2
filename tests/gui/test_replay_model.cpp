// The replay panel's model headless (no ImGui context, no window): loading with the command
// line's rules, gating by the workbench's table, re-gating on a new revision, recolouring, the
// statistics rows and a simulation folder read through core's SimulationFolder.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/io/g2o_file.hpp>
#include <gaittrust/io/simulation_report_file.hpp>
#include <gaittrust/model/curve.hpp>
#include <gaittrust/model/presets.hpp>
#include <memory>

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

namespace {

// A shipped graph, vertex id as the time, one gait cycle per 100 vertices, phase 0 half a vertex
// before vertex 0 (so no vertex sits on an interval's end): vertex i has phase (i + 0.5) / 100.
ReplayFiles shipped_graph(const char* name) {
  ReplayFiles f;
  f.input = std::string(GAITTRUST_SOURCE_DIR) + "/tests/data/" + name;
  f.use_phase_log = false;
  f.t0_s = -0.5;
  return f;
}

constexpr double kCyclePer100_rad_s = 2.0 * 3.141592653589793 / 100.0;

TrustTable intervals_table(double end_full, double end_half) {
  TrustTable t;
  t.intervals = {{0.0, end_full, 1.0}, {end_full, end_half, 0.5}};
  return t;
}

bool same_positions(const Trajectory& a, const Trajectory& b) {
  if (a.poses.size() != b.poses.size()) return false;
  for (std::size_t i = 0; i < a.poses.size(); ++i) {
    if (a.poses[i].position != b.poses[i].position) return false;
  }
  return true;
}

}  // namespace

TEST(ReplayModel, OptimisesAGraphInTheBackgroundAndTheToggleSwitchesTheDrawnPoses) {
  ReplayModel m;
  m.load(shipped_graph("intel.g2o"), ReplayColoring::phase, intervals_table(0.7, 0.8),
         kCyclePer100_rad_s);
  ASSERT_TRUE(m.optimizable());
  EXPECT_EQ(m.optimizations_started(), 1u);
  m.wait_for_optimization();
  ASSERT_TRUE(m.optimized());
  const Replay& r = m.replay();
  const auto& fo = r.filtered_optimized->result;
  EXPECT_TRUE(fo.converged);
  EXPECT_LT(fo.chi2_final, fo.chi2_initial);
  EXPECT_EQ(fo.vertices, static_cast<long long>(r.filtered_graph.vertices.size()));
  EXPECT_LE(r.unfiltered_optimized->result.chi2_final, 45.004696 * (1 + 1e-7));  // data README
  // Shown by default once in; the toggle switches both sides back to the vertices as gated.
  EXPECT_TRUE(m.showing_optimized());
  EXPECT_TRUE(same_positions(m.shown_filtered(), r.filtered_optimized->side.poses));
  EXPECT_TRUE(same_positions(m.shown_unfiltered(), r.unfiltered_optimized->side.poses));
  m.set_show_optimized(false);
  EXPECT_TRUE(same_positions(m.shown_filtered(), r.filtered.poses));
  EXPECT_TRUE(same_positions(m.shown_unfiltered(), r.unfiltered.poses));
  EXPECT_FALSE(same_positions(r.filtered.poses, r.filtered_optimized->side.poses));
  // The statistics list both sides' optimisation.
  const gui::ReplayStatistics st = m.statistics();
  std::vector<std::string> names;
  for (const auto& row : st.rows) names.push_back(row.name);
  for (const char* want : {"chi2 start > end", "iterations", "optimise time", "parts"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), want), names.end()) << want;
  }
  // Both optimised graphs export as g2o, exactly the optimised graphs.
  const auto path = (test_support::scratch() / "intel.optimized.g2o").string();
  for (const bool filtered : {true, false}) {
    m.export_optimized(path, filtered);
    const PoseGraph back = io::read_g2o_file(path);
    const PoseGraph& g = filtered ? r.filtered_optimized->graph : r.unfiltered_optimized->graph;
    EXPECT_EQ(io::format_g2o(back), io::format_g2o(g));
  }
}

TEST(ReplayModel, ANewerGatingStopsAndSupersedesTheRunningOptimisation) {
  // sphere2500 takes a second or more per side: re-gating at once stops the runs already started
  // (within one solver step) and only the newest gating's result is taken in.
  auto m = std::make_unique<ReplayModel>();
  m->load(shipped_graph("sphere2500.g2o"), ReplayColoring::phase, intervals_table(0.7, 0.8),
          kCyclePer100_rad_s);
  m->update(intervals_table(0.6, 0.7), 1, kCyclePer100_rad_s, ReplayColoring::phase);
  m->update(intervals_table(0.5, 0.9), 2, kCyclePer100_rad_s, ReplayColoring::phase);
  EXPECT_EQ(m->optimizations_started(), 3u);
  EXPECT_GE(m->optimizations_superseded(), 1u);
  m->wait_for_optimization();
  ASSERT_TRUE(m->optimized());
  const Replay& r = m->replay();
  EXPECT_EQ(r.filtered_graph.vertices.size(), 25u * 90u);  // the newest table: [0, 0.9)
  EXPECT_EQ(r.filtered_optimized->graph.vertices.size(), r.filtered_graph.vertices.size());
  EXPECT_TRUE(r.filtered_optimized->result.converged);
  // A re-gate after the result is in reuses the unfiltered optimisation.
  const double unfiltered_chi2 = r.unfiltered_optimized->result.chi2_final;
  m->update(intervals_table(0.7, 0.8), 3, kCyclePer100_rad_s, ReplayColoring::phase);
  EXPECT_FALSE(m->optimized());
  m->wait_for_optimization();
  ASSERT_TRUE(m->optimized());
  EXPECT_EQ(m->replay().unfiltered_optimized->result.chi2_final, unfiltered_chi2);
  EXPECT_EQ(m->replay().filtered_graph.vertices.size(), 25u * 80u);
  // Destroyed while a run is going: it is stopped and joined, nothing dangles.
  m->update(intervals_table(0.4, 0.6), 4, kCyclePer100_rad_s, ReplayColoring::phase);
  m.reset();
}

TEST(ReplayModel, ATrajectoryHasNothingToOptimise) {
  ReplayModel m;
  m.load(fr1(), ReplayColoring::phase, threshold_table(10.0), 1.0);
  EXPECT_FALSE(m.optimizable());
  EXPECT_EQ(m.optimizations_started(), 0u);
  m.wait_for_optimization();
  EXPECT_FALSE(m.optimized());
  EXPECT_NE(input_error_of([&] { m.export_optimized("x.g2o", true); }).find("expected a g2o graph"),
            std::string::npos);
}

namespace {

bool same_numbers(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](double x, double y) {
           return x == y || (std::isnan(x) && std::isnan(y));
         });
}

// What `m` shows after its re-gates is what a model loaded afresh with the same table, rate and
// colouring shows (the kept phases and colours are the ones a new gating computes).
void expect_as_loaded_afresh(ReplayModel& m, const ReplayFiles& files, const TrustTable& table,
                             double omega, ReplayColoring coloring) {
  ReplayModel fresh;
  fresh.load(files, coloring, table, omega);
  fresh.set_show_optimized(false);
  m.set_show_optimized(false);
  const Replay &a = m.replay(), &b = fresh.replay();
  EXPECT_TRUE(same_numbers(a.phase, b.phase));
  EXPECT_TRUE(same_numbers(a.trust, b.trust));
  EXPECT_TRUE(same_numbers(a.filtered_phase, b.filtered_phase));
  EXPECT_TRUE(same_numbers(a.filtered_trust, b.filtered_trust));
  EXPECT_EQ(a.kept, b.kept);
  EXPECT_TRUE(same_positions(m.shown_unfiltered(), fresh.shown_unfiltered()));
  EXPECT_TRUE(same_positions(m.shown_filtered(), fresh.shown_filtered()));
  EXPECT_EQ(m.colors_unfiltered(), fresh.colors_unfiltered());
  EXPECT_EQ(m.colors_filtered(), fresh.colors_filtered());
  EXPECT_EQ(m.bounds().centre, fresh.bounds().centre);
  EXPECT_EQ(m.bounds().extent_m, fresh.bounds().extent_m);
  EXPECT_EQ(m.axis_length_m(), fresh.axis_length_m());
}

}  // namespace

TEST(ReplayModel, FramesWithNothingChangedDoNotGateAndANewTableGatesOnce) {
  ReplayModel m;
  const TrustTable t10 = threshold_table(10.0), t25 = threshold_table(25.0);
  m.load(fr1(), ReplayColoring::phase, t10, 1.0);
  ASSERT_EQ(m.gatings(), 1u);  // the load's own
  for (int frame = 0; frame < 50; ++frame) {
    m.update(t10, 1, 1.0, ReplayColoring::phase);
  }
  EXPECT_EQ(m.gatings(), 1u);
  // A new revision whose table is the same (a timing edit, the gait's name): nothing to gate.
  m.update(t10, 2, 1.0, ReplayColoring::phase);
  EXPECT_EQ(m.gatings(), 1u);
  // The rate does not move a phase log's phases.
  m.update(t10, 2, 2.0, ReplayColoring::phase);
  EXPECT_EQ(m.gatings(), 1u);
  // Another table gates once, however many frames show it.
  for (int frame = 0; frame < 50; ++frame) {
    m.update(t25, 3, 2.0, ReplayColoring::phase);
  }
  EXPECT_EQ(m.gatings(), 2u);
  expect_as_loaded_afresh(m, m.files(), t25, 2.0, ReplayColoring::phase);
  // Recolouring is no gating.
  m.update(t25, 3, 2.0, ReplayColoring::trust);
  EXPECT_EQ(m.gatings(), 2u);
  expect_as_loaded_afresh(m, m.files(), t25, 2.0, ReplayColoring::trust);
  m.update(t10, 4, 2.0, ReplayColoring::phase);
  EXPECT_EQ(m.gatings(), 3u);
  expect_as_loaded_afresh(m, m.files(), t10, 2.0, ReplayColoring::phase);
}

TEST(ReplayModel, TheGaitsRateRegatesAGraphWithItsNewPhases) {
  // A graph phased by the gait: the rate moves every vertex's phase, a new table only its trust.
  ReplayModel m;
  const ReplayFiles f = shipped_graph("intel.g2o");
  const TrustTable a = intervals_table(0.7, 0.8), b = intervals_table(0.3, 0.5);
  m.load(f, ReplayColoring::phase, a, kCyclePer100_rad_s);
  m.update(b, 1, kCyclePer100_rad_s, ReplayColoring::phase);
  EXPECT_EQ(m.gatings(), 2u);
  expect_as_loaded_afresh(m, f, b, kCyclePer100_rad_s, ReplayColoring::phase);
  m.update(b, 1, 1.5 * kCyclePer100_rad_s, ReplayColoring::phase);
  EXPECT_EQ(m.gatings(), 3u);
  expect_as_loaded_afresh(m, f, b, 1.5 * kCyclePer100_rad_s, ReplayColoring::phase);
  m.update(a, 2, 1.5 * kCyclePer100_rad_s, ReplayColoring::error);
  EXPECT_EQ(m.gatings(), 4u);
  expect_as_loaded_afresh(m, f, a, 1.5 * kCyclePer100_rad_s, ReplayColoring::error);
}
