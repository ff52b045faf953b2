// report.json of format 2 (edges by kind, the optimised run) and format 1 (written before the
// back end): exact round trips, and what the reader refuses.
#include <gtest/gtest.h>

#include <functional>
#include <gaittrust/io/simulation_report_file.hpp>
#include <gaittrust/text/text_file.hpp>
#include <nlohmann/json.hpp>

#include "../support/input_error_message.hpp"

namespace {

using namespace gaittrust;

SimulationReport format2_report() {
  SimulationReport s;
  s.gait = "slither";
  s.frames = 30;
  s.trusted_frames = 8;
  s.unfiltered.frames_used = 30;
  s.unfiltered.vertices = 30;
  s.unfiltered.edges = 80;
  s.unfiltered.edges_by_kind = SimulationEdgeKinds{29, 40, 11};
  s.unfiltered.ate = AteResult{30, 0.03, 0.02, 0.02, 0.05, 1.0};
  s.unfiltered.map_points = 100;
  s.unfiltered.map_rms_m = 0.02;
  SimulationOptimizedRun& o = s.unfiltered.optimized.emplace();
  o.chi2_initial = 1234.5;
  o.chi2_final = 321.25;
  o.iterations = 7;
  o.converged = true;
  o.robust = RobustKernel::cauchy;
  o.robust_width = 3.55;
  o.outlier_edges = 3;
  o.ate = AteResult{30, 0.01, 0.01, 0.01, 0.02, 1.0};
  o.rpe = RpeResult{29, 0.01, 0.005, 0.03, 0.4};
  o.map_points = 90;
  o.map_rms_m = 0.01;
  s.filtered.frames_used = 8;  // tracked nothing: no graph, nothing optimised
  s.filtered.tracking_failures = 8;
  s.filtered.edges_by_kind = SimulationEdgeKinds{};
  return s;
}

using test_support::input_error_of;

}  // namespace

TEST(SimulationReportFormat2, RoundTripsExactlyWithEdgeKindsAndTheOptimisedRun) {
  const std::string text = io::format_simulation_report(format2_report());
  const SimulationReport back = io::parse_simulation_report(text, "report.json");
  EXPECT_EQ(io::format_simulation_report(back), text);
  const auto j = nlohmann::json::parse(text);
  EXPECT_EQ(j["format"], "gaittrust.simulation/2");
  EXPECT_EQ(j["unfiltered"]["edges_by_kind"],
            nlohmann::json::parse(R"({"odometry":29,"recent_keyframe":40,"loop_closure":11})"));
  EXPECT_EQ(j["unfiltered"]["optimized"]["robust"],
            nlohmann::json::parse(R"({"kind":"cauchy","width":3.55})"));
  EXPECT_TRUE(j["filtered"]["optimized"].is_null());
  ASSERT_TRUE(back.unfiltered.optimized.has_value());
  EXPECT_EQ(back.unfiltered.optimized->chi2_final, 321.25);
  EXPECT_EQ(back.unfiltered.optimized->outlier_edges, 3);
  EXPECT_EQ(back.unfiltered.edges_by_kind->loop_closure, 11);
}

TEST(SimulationReportFormat2, AReportWrittenBeforeTheBackEndIsStillReadAndWrittenBackAsItWas) {
  // tests/sim/data/report_format1.json: written by `gaittrust simulate` before the back end
  // (slither, 4 s at 15 fps, 320x240).
  const std::string path =
      std::string(GAITTRUST_SOURCE_DIR) + "/tests/sim/data/report_format1.json";
  const SimulationReport r = io::read_simulation_report(path);
  EXPECT_EQ(r.unfiltered.vertices, 60);
  EXPECT_FALSE(r.unfiltered.edges_by_kind.has_value());
  EXPECT_FALSE(r.unfiltered.optimized.has_value());
  EXPECT_EQ(io::format_simulation_report(r), io::read_text_file(path));
}

TEST(SimulationReportFormat2, WhatTheSimulationCannotHaveWrittenIsRefusedNamingTheKey) {
  const auto j = nlohmann::ordered_json::parse(io::format_simulation_report(format2_report()));
  auto broken = [&](const std::function<void(nlohmann::ordered_json&)>& edit) {
    auto copy = j;
    edit(copy);
    return input_error_of([&] { io::parse_simulation_report(copy.dump(), "r.json"); });
  };
  EXPECT_EQ(
      broken([](auto& d) { d["unfiltered"]["edges_by_kind"]["loop_closure"] = 12; }),
      "r.json: key unfiltered.edges_by_kind: expected kinds that add up to edges (80), got 81");
  EXPECT_EQ(broken([](auto& d) { d["unfiltered"].erase("edges_by_kind"); }),
            "r.json: key unfiltered.edges_by_kind: expected this key, it is missing");
  EXPECT_EQ(broken([](auto& d) {
              d["unfiltered"]["optimized"] = nullptr;
            }).rfind("r.json: key unfiltered.optimized: expected the optimised run", 0),
            0u);
  EXPECT_EQ(broken([](auto& d) { d["filtered"]["optimized"] = d["unfiltered"]["optimized"]; }),
            "r.json: key filtered.optimized: expected null (the run has no vertices)");
  EXPECT_EQ(broken([](auto& d) {
              d["unfiltered"]["optimized"]["chi2_final"] = -1;
            }).rfind("r.json: key unfiltered.optimized.chi2_final: expected a chi2", 0),
            0u);
  EXPECT_EQ(broken([](auto& d) {
              d["unfiltered"]["optimized"]["converged"] = 1;
            }).rfind("r.json: key unfiltered.optimized.converged: expected true or false", 0),
            0u);
  EXPECT_EQ(broken([](auto& d) {
              d["unfiltered"]["optimized"]["robust"]["kind"] = "tukey";
            }).rfind("r.json: key unfiltered.optimized.robust.kind:", 0),
            0u);
  EXPECT_EQ(broken([](auto& d) { d["unfiltered"]["optimized"]["robust"]["width"] = nullptr; }),
            "r.json: key unfiltered.optimized.robust.width: expected a number > 0");
  EXPECT_EQ(broken([](auto& d) {
              d["unfiltered"]["optimized"]["extra"] = 1;
            }).rfind("r.json: key unfiltered.optimized.extra:", 0),
            0u);
  // Format 1 has no such keys: a format-1 report with them is refused too.
  EXPECT_EQ(broken([](auto& d) {
              d["format"] = "gaittrust.simulation/1";
            }).rfind("r.json: key unfiltered.edges_by_kind:", 0),
            0u);
}

TEST(SimulationReportFormat2, PhysicsMotionRoundTripsWithNoStride) {
  SimulationReport s = format2_report();
  s.motion = MotionKind::physics;
  s.speed_m_s = 0.0;
  const std::string text = io::format_simulation_report(s);
  const auto j = nlohmann::json::parse(text);
  EXPECT_EQ(j["motion"], "physics");
  EXPECT_FALSE(j.contains("stride_m"));
  const SimulationReport back = io::parse_simulation_report(text, "report.json");
  EXPECT_EQ(back.motion, MotionKind::physics);
  EXPECT_EQ(io::format_simulation_report(back), text);
  auto bad = j;
  bad["motion"] = "teleport";
  EXPECT_NE(
      input_error_of([&] { io::parse_simulation_report(bad.dump(), "r.json"); }).find("motion"),
      std::string::npos);
}
