// A replay's graphs optimised: the three trust weightings on a constructed graph with a smooth
// trust rule (0 < G < 1 as well as 0 and 1), exact properties of uniform weights, and a gated
// graph in several parts.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <fstream>
#include <gaittrust/error.hpp>
#include <gaittrust/io/g2o_file.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/io/replay_report.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/slam/graph_algebra.hpp>
#include <gaittrust/slam/graph_optimizer.hpp>
#include <gaittrust/slam/replay.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>

#include "../support/run_program.hpp"
#include "../support/shared_helpers.hpp"

using namespace gaittrust;
using test_support::run;
using test_support::scratch;
using test_support::slurp;

namespace {

using std::numbers::pi;
using Result = test_support::RunResult;

// Vertex i at time i, one gait cycle per 10 s: vertex i has phase i / 10.
std::function<std::optional<double>(double)> tenth_phase() {
  return [](double t) -> std::optional<double> { return wrap_phase(t / 10.0); };
}

Eigen::Isometry3d true_pose(int i) {
  // Around a circle of radius 3 m, 12 degrees a step: three laps' worth of loop closures.
  const double a = 12.0 * pi / 180.0 * i;
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() = Eigen::Vector3d(3.0 * std::cos(a), 3.0 * std::sin(a), 0.0);
  p.linear() = Eigen::AngleAxisd(a + pi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return p;
}

GraphEdge measured(int from, int to, std::mt19937& rng, double sigma_m, double sigma_rad) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<double> z = g2o_pose_of(true_pose(from).inverse() * true_pose(to), 2);
  z[0] += sigma_m * n(rng);
  z[1] += sigma_m * n(rng);
  z[2] += sigma_rad * n(rng);
  const Eigen::Vector3d s(sigma_m, sigma_m, sigma_rad);
  const Eigen::Matrix3d info = s.cwiseAbs2().cwiseInverse().asDiagonal();
  return {from, to, z, upper_triangle_of(info)};
}

// 30 vertices (0 .. 29) of dead reckoning along noisy sequential edges, FIX 0, and the loops
// 0 -> 10, 10 -> 20 and 5 -> 15 (all between vertices a smooth rule below trusts).
PoseGraph circle_graph() {
  std::mt19937 rng(7);
  PoseGraph g;
  g.dimension = 2;
  std::vector<GraphEdge> seq;
  for (int i = 0; i + 1 < 30; ++i) {
    seq.push_back(measured(i, i + 1, rng, 0.05, 0.03));
  }
  Eigen::Isometry3d x = true_pose(0);
  for (int i = 0; i < 30; ++i) {
    g.order.emplace_back('v', g.vertices.size());
    g.vertices.push_back({i, g2o_pose_of(x, 2)});
    if (i + 1 < 30) {
      x = x * pose_of(seq[static_cast<std::size_t>(i)].measurement, 2);
    }
  }
  g.order.emplace_back('f', 0);
  g.fixed.push_back(0);
  for (auto& e : seq) {
    g.order.emplace_back('e', g.edges.size());
    g.edges.push_back(std::move(e));
  }
  for (const auto& [a, b] : {std::pair{0, 10}, {10, 20}, {5, 15}}) {
    g.order.emplace_back('e', g.edges.size());
    g.edges.push_back(measured(a, b, rng, 0.01, 0.005));
  }
  return g;
}

Trajectory circle_truth() {
  Trajectory t;
  for (int i = 0; i < 30; ++i) {
    t.poses.push_back(stamped_pose(i, true_pose(i)));
  }
  return t;
}

// A smooth rule sampled at phi = k / 20: G = 1 below 0.2, then down to 0.3 at 0.5, 0 from 0.55.
// Vertex i (phase i / 10 mod 1): 0, 1 -> 1; 2 -> 0.9; 3 -> 0.7; 4 -> 0.5; 5 -> 0.3; 6 .. 9 -> 0.
TrustTable smooth_table() {
  TrustTable t;
  t.kind = TrustKind::sampled;
  t.samples.assign(20, 0.0);
  for (int k = 0; k <= 10; ++k) {
    t.samples[static_cast<std::size_t>(k)] = k <= 3 ? 1.0 : 1.0 - 0.1 * (k - 3);
  }
  return t;
}

TrustTable uniform_table(double g) {
  TrustTable t;
  t.intervals = {{0.0, 1.0, g}};
  return t;
}

Replay optimized_replay(const ReplaySource& src, const TrustTable& table, TrustWeighting w,
                        const Trajectory* gt) {
  Replay r = run_replay(src, tenth_phase(), table, gt, 0.02, nullptr, w);
  GraphOptimizerOptions o;
  o.source = "circle";
  optimize_replay(r, src, gt, o);
  return r;
}

std::map<long long, std::vector<double>> estimates(const PoseGraph& g) {
  std::map<long long, std::vector<double>> out;
  for (const auto& v : g.vertices) {
    out[v.id] = v.estimate;
  }
  return out;
}

double max_difference(const PoseGraph& a, const PoseGraph& b) {
  const auto ea = estimates(a), eb = estimates(b);
  double d = 0.0;
  for (const auto& [id, x] : ea) {
    if (!eb.count(id)) {
      continue;
    }
    for (std::size_t k = 0; k < x.size(); ++k) {
      d = std::max(d, std::abs(x[k] - eb.at(id)[k]));
    }
  }
  return d;
}

}  // namespace

TEST(ReplayOptimization, TheThreeWeightingsOfASmoothRuleGiveDifferentSensibleGraphs) {
  ReplaySource src;
  src.graph = circle_graph();
  const Trajectory gt = circle_truth();
  const TrustTable table = smooth_table();
  const Replay drop = optimized_replay(src, table, TrustWeighting::drop, &gt);
  const Replay scale = optimized_replay(src, table, TrustWeighting::scale, &gt);
  const Replay both = optimized_replay(src, table, TrustWeighting::drop_and_scale, &gt);

  // drop: 6 .. 9, 16 .. 19, 26 .. 29 dropped; bridges 5 -> 10 and 15 -> 20 (the last run has no
  // kept vertex after it); 15 sequential edges, 2 bridges, 3 loops, none scaled: one part.
  EXPECT_EQ(drop.filtered_graph.vertices.size(), 18u);
  EXPECT_EQ(drop.filtered_graph.edges.size(), 20u);
  EXPECT_EQ(drop.bridged_edges, 2u);
  EXPECT_EQ(drop.scaled_edges, 0u);
  EXPECT_EQ(drop.filtered_optimized->result.parts, 1u);
  for (const auto& e : drop.filtered_graph.edges) {
    if (e.to == e.from + 1) {
      EXPECT_EQ(e.information, src.graph->edges[static_cast<std::size_t>(e.from)].information);
    }
  }
  // drop+scale: the same vertices and edges, information scaled by min G.
  EXPECT_EQ(both.filtered.ids, drop.filtered.ids);
  EXPECT_EQ(both.filtered.edges, drop.filtered.edges);
  EXPECT_GT(both.scaled_edges, 0u);
  EXPECT_EQ(both.filtered_optimized->result.parts, 1u);
  // scale: nothing dropped; the 14 edges at a G = 0 vertex keep zero information, so each of
  // the 12 G = 0 vertices is a part of its own, held where it was, beside the trusted part that
  // the loops join: 13 parts.
  EXPECT_EQ(scale.filtered_graph.vertices.size(), 30u);
  EXPECT_EQ(scale.filtered_graph.edges.size(), 32u);
  EXPECT_EQ(scale.dropped, 0u);
  EXPECT_EQ(scale.bridged_edges, 0u);
  EXPECT_EQ(scale.zero_weight_edges, 14u);
  EXPECT_EQ(scale.filtered_optimized->result.parts, 13u);
  const auto initial = estimates(*src.graph);
  const auto scaled = estimates(scale.filtered_optimized->graph);
  for (long long id : {6, 7, 8, 9, 16, 17, 18, 19, 26, 27, 28, 29}) {
    EXPECT_EQ(scaled.at(id), initial.at(id)) << id;
  }
  EXPECT_NE(scaled.at(3), initial.at(3));

  // Each converged downhill, and the three results differ from each other.
  for (const Replay* r : {&drop, &scale, &both}) {
    const auto& o = r->filtered_optimized->result;
    EXPECT_TRUE(o.converged);
    EXPECT_LT(o.chi2_final, o.chi2_initial);
    ASSERT_TRUE(r->filtered_optimized->side.ate);
  }
  EXPECT_GT(max_difference(drop.filtered_optimized->graph, both.filtered_optimized->graph), 1e-4);
  EXPECT_GT(max_difference(scale.filtered_optimized->graph, both.filtered_optimized->graph), 1e-4);
  EXPECT_GT(max_difference(scale.filtered_optimized->graph, drop.filtered_optimized->graph), 1e-4);
  const double c_drop = drop.filtered_optimized->result.chi2_final;
  const double c_scale = scale.filtered_optimized->result.chi2_final;
  const double c_both = both.filtered_optimized->result.chi2_final;
  EXPECT_NE(c_drop, c_both);
  EXPECT_NE(c_scale, c_both);
  // The loops pull the dead reckoning back onto the circle: the optimised graphs are closer to
  // the truth than the vertices as they came (both sides; the filtered ones with bridges).
  const double ate_in = drop.unfiltered.ate->summary.rmse_m;
  EXPECT_LT(drop.unfiltered_optimized->side.ate->summary.rmse_m, ate_in);
  EXPECT_LT(drop.filtered_optimized->side.ate->summary.rmse_m, drop.filtered.ate->summary.rmse_m);
  EXPECT_LT(both.filtered_optimized->side.ate->summary.rmse_m, both.filtered.ate->summary.rmse_m);
  // The unfiltered side does not depend on the weighting.
  EXPECT_EQ(drop.unfiltered_optimized->result.chi2_final,
            scale.unfiltered_optimized->result.chi2_final);
}

TEST(ReplayOptimization, UniformWeightsMoveNothingAndScaleChi2) {
  // G = 0.5 everywhere: nothing is dropped, so drop is the input graph itself and optimises to
  // the unfiltered result exactly; scale (and drop+scale) halves every information matrix, which
  // leaves the minimiser where it was and halves chi2.
  ReplaySource src;
  src.graph = circle_graph();
  const TrustTable half = uniform_table(0.5);
  const Replay drop = optimized_replay(src, half, TrustWeighting::drop, nullptr);
  const Replay scale = optimized_replay(src, half, TrustWeighting::scale, nullptr);
  const Replay both = optimized_replay(src, half, TrustWeighting::drop_and_scale, nullptr);
  const auto& u = drop.unfiltered_optimized->result;
  EXPECT_EQ(estimates(drop.filtered_optimized->graph), estimates(drop.unfiltered_optimized->graph));
  EXPECT_EQ(drop.filtered_optimized->result.chi2_final, u.chi2_final);
  EXPECT_LT(max_difference(scale.filtered_optimized->graph, drop.unfiltered_optimized->graph),
            1e-7);
  EXPECT_NEAR(scale.filtered_optimized->result.chi2_final, 0.5 * u.chi2_final, 1e-9 * u.chi2_final);
  EXPECT_EQ(estimates(both.filtered_optimized->graph), estimates(scale.filtered_optimized->graph));
}

TEST(ReplayOptimization, AStepRuleGivesTheSameGraphUnderDropAndDropScale) {
  // G is 0 or 1: scaling changes nothing, so drop and drop+scale gate to the same graph.
  ReplaySource src;
  src.graph = circle_graph();
  TrustTable step;
  step.intervals = {{0.0, 0.55, 1.0}};
  const Replay drop =
      run_replay(src, tenth_phase(), step, nullptr, 0.02, nullptr, TrustWeighting::drop);
  const Replay both = run_replay(src, tenth_phase(), step, nullptr);
  ASSERT_EQ(drop.filtered_graph.edges.size(), both.filtered_graph.edges.size());
  for (std::size_t k = 0; k < drop.filtered_graph.edges.size(); ++k) {
    EXPECT_EQ(drop.filtered_graph.edges[k].information, both.filtered_graph.edges[k].information);
  }
  EXPECT_EQ(both.scaled_edges, 0u);
}

TEST(ReplayOptimization, AGatedGraphInTwoPartsIsOptimisedPartByPart) {
  // A chain 0 .. 9 without the edge 4 -> 5, tied together by the loop 3 -> 6. Dropping 3, 4, 5
  // leaves a gap that cannot be bridged (no 4 -> 5) and drops the loop: the gated graph falls into
  // {0, 1, 2} (held by FIX 0) and {6 .. 9}, held at 6, its first vertex.
  PoseGraph g = circle_graph();
  PoseGraph chain;
  chain.dimension = 2;
  for (int i = 0; i < 10; ++i) {
    chain.order.emplace_back('v', chain.vertices.size());
    chain.vertices.push_back(g.vertices[static_cast<std::size_t>(i)]);
  }
  chain.order.emplace_back('f', 0);
  chain.fixed.push_back(0);
  std::mt19937 rng(3);
  for (int i = 0; i < 9; ++i) {
    if (i != 4) {
      chain.order.emplace_back('e', chain.edges.size());
      chain.edges.push_back(g.edges[static_cast<std::size_t>(i)]);
    }
  }
  chain.order.emplace_back('e', chain.edges.size());
  chain.edges.push_back(measured(3, 6, rng, 0.01, 0.005));
  chain.order.emplace_back('e', chain.edges.size());
  chain.edges.push_back(measured(6, 9, rng, 0.01, 0.005));
  ReplaySource src;
  src.graph = chain;
  TrustTable table;
  table.intervals = {{0.0, 0.25, 1.0}, {0.55, 1.0, 1.0}};
  const Replay r = optimized_replay(src, table, TrustWeighting::drop_and_scale, nullptr);
  EXPECT_EQ(r.unbridged_gaps, 1u);
  EXPECT_EQ(r.unfiltered_optimized->result.parts, 1u);
  EXPECT_EQ(r.filtered_optimized->result.parts, 2u);
  EXPECT_EQ(r.filtered_optimized->result.gauge, (std::vector<long long>{0, 6}));
  EXPECT_TRUE(r.filtered_optimized->result.converged);
  EXPECT_EQ(estimates(r.filtered_optimized->graph).at(6), estimates(chain).at(6));
  EXPECT_NE(estimates(r.filtered_optimized->graph).at(8), estimates(chain).at(8));
  // Without fix_each_part the optimiser refuses the same graph, naming the loose part.
  PoseGraph gated = r.filtered_graph;
  GraphOptimizerOptions strict;
  strict.source = "gated.g2o";
  try {
    optimize_graph(gated, strict);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("got 4 vertices that are not (the first is vertex 6)"),
              std::string::npos)
        << e.what();
  }
  // The report says how many parts each side was held in.
  const auto report = nlohmann::json::parse(io::format_replay_report(r, false));
  EXPECT_EQ(report["optimized"]["unfiltered"]["parts"], 1);
  EXPECT_EQ(report["optimized"]["filtered"]["parts"], 2);
  EXPECT_EQ(report["weighting"], "drop+scale");
  EXPECT_FALSE(report["optimized"]["filtered"].contains("ate"));
}

TEST(ReplayOptimization, WithoutOptimisationTheReportIsAsBefore) {
  ReplaySource src;
  src.graph = circle_graph();
  const Trajectory gt = circle_truth();
  const Replay r = run_replay(src, tenth_phase(), smooth_table(), &gt);
  const auto report = nlohmann::ordered_json::parse(io::format_replay_report(r, true));
  std::vector<std::string> keys;
  for (const auto& [k, v] : report.items()) {
    keys.push_back(k);
  }
  EXPECT_EQ(keys,
            (std::vector<std::string>{"input", "before", "after", "dropped", "outside_phase_log",
                                      "edges", "fix_moved", "ate", "rpe"}));
  EXPECT_EQ(report["edges"].size(), 4u);
  EXPECT_EQ(trust_weighting_of("drop+scale"), TrustWeighting::drop_and_scale);
  EXPECT_EQ(trust_weighting_of("scale"), TrustWeighting::scale);
  EXPECT_EQ(trust_weighting_of("drop"), TrustWeighting::drop);
  EXPECT_FALSE(trust_weighting_of("Drop"));
}

TEST(ReplayOptimization, CommandLineOnIntelAgreesWithGraphOptimizeOnTheGatedGraph) {
  // intel.g2o (shipped, 1728 vertices), vertex i at (i + 0.5) / 100 s (no vertex on an
  // interval's end), one gait cycle a second: each cycle's 100 vertices are trusted for phase
  // [0, 0.7) with G = 1 and [0.7, 0.8) with G = 0.5, dropped after. Ground truth: intel optimised
  // by `graph optimize`, as TUM.
  const std::string data = std::string(GAITTRUST_SOURCE_DIR) + "/tests/data/";
  const std::string intel = data + "intel.g2o";
  const auto dir = scratch() / "replay_intel";
  std::filesystem::create_directories(dir);
  const auto p = [&](const char* name) { return test_support::quoted(dir / name); };
  {
    std::ofstream s(dir / "intel.stamps");
    for (int i = 0; i < 1728; ++i) s << i << " " << (i + 0.5) / 100.0 << "\n";
  }
  Gait gait = *find_preset("sidewind");
  gait.temporal_freq_rad_s = 2 * pi;
  io::write_gait_file((dir / "g.gait.json").string(), gait);
  TrustTable table;
  table.gait = "sidewind";
  table.intervals = {{0.0, 0.7, 1.0}, {0.7, 0.8, 0.5}};
  io::write_trust_file((dir / "t.trust.json").string(), table, io::TrustFileFormat::json);
  Result full = run("graph optimize '" + intel + "' --out " + p("full.g2o"));
  ASSERT_EQ(full.code, 0) << full.err;
  Result conv = run("graph convert " + p("full.g2o") + " --stamps " + p("intel.stamps") +
                    " --out " + p("gt.tum"));
  ASSERT_EQ(conv.code, 0) << conv.err;
  const std::string common = "replay --trajectory '" + intel + "' --stamps " + p("intel.stamps") +
                             " --gait " + p("g.gait.json") + " --t0 0 --trust " +
                             p("t.trust.json") + " --groundtruth " + p("gt.tum");
  Result r = run(common + " --filtered-out " + p("gated.g2o") + " --optimized-out " + p("opt.g2o") +
                 " --report " + p("rep.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rep = nlohmann::json::parse(slurp(dir / "rep.json"));
  EXPECT_EQ(rep["weighting"], "drop+scale");
  EXPECT_EQ(rep["after"]["vertices"], 17 * 80 + 28);  // 0 .. 1727: 17 whole cycles and 28 more
  EXPECT_EQ(rep["optimized"]["filtered"]["parts"], 1);
  // The unfiltered side: intel as it is, to the reference minimum of tests/data/README.md (an
  // independent optimiser), and its ATE against its own optimum is zero.
  const auto& u = rep["optimized"]["unfiltered"];
  EXPECT_LE(u["optimization"]["chi2_final"].get<double>(), 45.004696 * (1 + 1e-7));
  EXPECT_LT(u["ate"]["rmse_m"].get<double>(), 1e-6);
  // The gated side: what `graph optimize` makes of the gated graph replay wrote, and what `ate`
  // says of its vertices.
  Result g = run("graph optimize " + p("gated.g2o") + " --out " + p("gopt.g2o") + " --report " +
                 p("g.json"));
  ASSERT_EQ(g.code, 0) << g.err;
  auto expected = nlohmann::json::parse(slurp(dir / "g.json"));
  auto got = rep["optimized"]["filtered"]["optimization"];
  EXPECT_NEAR(got["chi2_final"].get<double>(), expected["chi2_final"].get<double>(),
              1e-9 * expected["chi2_final"].get<double>());
  EXPECT_LT(got["chi2_final"].get<double>(), got["chi2_initial"].get<double>());
  for (auto* j : {&expected, &got}) {
    j->erase("time_s");
    j->erase("chi2_final");
  }
  EXPECT_EQ(got, expected);
  Result c2 = run("graph convert " + p("gopt.g2o") + " --stamps " + p("intel.stamps") + " --out " +
                  p("gopt.tum"));
  ASSERT_EQ(c2.code, 0) << c2.err;
  Result ate = run("ate --estimate " + p("gopt.tum") + " --groundtruth " + p("gt.tum"));
  ASSERT_EQ(ate.code, 0) << ate.err;
  const auto a = nlohmann::json::parse(ate.out);
  const auto& f = rep["optimized"]["filtered"]["ate"];
  EXPECT_EQ(f["pairs"], a["pairs"]);
  EXPECT_NEAR(f["rmse_m"].get<double>(), a["rmse_m"].get<double>(), 1e-9);
  EXPECT_GT(f["rmse_m"].get<double>(), 1e-3);  // the gated graph lost constraints: not the optimum
  // The optimised graph written is the one `graph optimize` wrote, to its printed precision.
  EXPECT_LT(max_difference(io::read_g2o_file((dir / "opt.g2o").string()),
                           io::read_g2o_file((dir / "gopt.g2o").string())),
            1e-6);
  // --no-optimize: the report of before, which the default report extends.
  Result n = run(common + " --no-optimize");
  ASSERT_EQ(n.code, 0) << n.err;
  auto before = nlohmann::json::parse(n.out);
  EXPECT_FALSE(before.contains("optimized"));
  EXPECT_FALSE(before.contains("weighting"));
  auto extended = rep;
  extended.erase("optimized");
  extended.erase("weighting");
  extended["edges"].erase("zero_weight");
  EXPECT_EQ(before, extended);
}

TEST(ReplayOptimization, CommandLineRefusesGraphOptionsOnATrajectory) {
  const std::string data = std::string(GAITTRUST_SOURCE_DIR) + "/tests/data/";
  const std::string traj = "--trajectory '" + data + "freiburg1_xyz-rgbdslam.txt' --phase-log '" +
                           data + "freiburg1_xyz-phase.csv' --trust ";
  TrustTable table;
  table.intervals = {{0.0, 0.5, 1.0}};
  const auto trust = (scratch() / "half.trust.json").string();
  io::write_trust_file(trust, table, io::TrustFileFormat::json);
  Result plain = run("replay " + traj + "'" + trust + "'");
  ASSERT_EQ(plain.code, 0) << plain.err;
  EXPECT_EQ(plain.out.find("optimized"), std::string::npos);
  Result same = run("replay " + traj + "'" + trust + "' --no-optimize");
  EXPECT_EQ(same.out, plain.out);
  Result w = run("replay " + traj + "'" + trust + "' --weighting scale");
  EXPECT_EQ(w.code, 2);
  EXPECT_NE(w.err.find("--weighting: expected a g2o graph"), std::string::npos) << w.err;
  Result o = run("replay " + traj + "'" + trust + "' --optimized-out '" +
                 (scratch() / "x.g2o").string() + "'");
  EXPECT_EQ(o.code, 2);
  EXPECT_FALSE(std::filesystem::exists(scratch() / "x.g2o"));
  Result bad = run("replay " + traj + "'" + trust + "' --weighting both");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("expected drop, scale or drop+scale"), std::string::npos) << bad.err;
  Result help = run("replay --help");
  EXPECT_NE(help.out.find("TUM trajectory is only gated"), std::string::npos) << help.out;
}
