// Pose-graph algebra and gating on constructed graphs whose results are known by hand.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <gaittrust/io/g2o_file.hpp>
#include <gaittrust/io/vertex_stamps.hpp>
#include <gaittrust/slam/graph_algebra.hpp>
#include <gaittrust/slam/graph_gating.hpp>
#include <gaittrust/slam/replay.hpp>
#include <numbers>
#include <random>

using namespace gaittrust;

namespace {

using std::numbers::pi;

GraphEdge edge2d(long long from, long long to, double x, double y, double th,
                 Eigen::Vector3d sigma = {0.1, 0.2, 0.05}) {
  Eigen::Matrix3d info = sigma.cwiseAbs2().cwiseInverse().asDiagonal();
  return {from, to, {x, y, th}, upper_triangle_of(info)};
}

Eigen::MatrixXd covariance(const GraphEdge& e, int dimension) {
  return information_of(e, dimension).inverse();
}

// A 2D chain 0 -> 1 -> ... -> n-1 of unit steps along x, vertices on the x axis, one loop edge.
PoseGraph chain2d(int n) {
  PoseGraph g;
  g.dimension = 2;
  for (int i = 0; i < n; ++i) {
    g.order.emplace_back('v', g.vertices.size());
    g.vertices.push_back({i, {static_cast<double>(i), 0.0, 0.0}});
  }
  g.order.emplace_back('f', 0);
  g.fixed.push_back(0);
  for (int i = 0; i + 1 < n; ++i) {
    g.order.emplace_back('e', g.edges.size());
    g.edges.push_back(edge2d(i, i + 1, 1, 0, 0));
  }
  g.order.emplace_back('e', g.edges.size());
  g.edges.push_back(edge2d(0, n - 1, n - 1.0, 0, 0));
  return g;
}

TrustTable table(std::vector<TrustInterval> intervals) {
  TrustTable t;
  t.intervals = std::move(intervals);
  return t;
}

// Vertex i at time i, one gait cycle per 10 s: vertex i has phase i / 10.
std::function<std::optional<double>(double)> tenth_phase() {
  return [](double t) -> std::optional<double> { return wrap_phase(t / 10.0); };
}

}  // namespace

TEST(GraphAlgebra, ComposesTwoStepsByHand) {
  // Two steps of 1 m along x with sigma = (sx, sy, sth) each. A heading error at the middle vertex
  // swings the end by 1 m sideways, so var(y) = 2 sy^2 + sth^2, cov(y, th) = sth^2,
  // var(th) = 2 sth^2, var(x) = 2 sx^2.
  const GraphEdge e = compose_edges(edge2d(0, 1, 1, 0, 0), edge2d(1, 2, 1, 0, 0), 2);
  EXPECT_EQ(e.from, 0);
  EXPECT_EQ(e.to, 2);
  EXPECT_NEAR(e.measurement[0], 2.0, 1e-15);
  EXPECT_NEAR(e.measurement[1], 0.0, 1e-15);
  const Eigen::MatrixXd c = covariance(e, 2);
  EXPECT_NEAR(c(0, 0), 2 * 0.01, 1e-12);
  EXPECT_NEAR(c(1, 1), 2 * 0.04 + 0.0025, 1e-12);
  EXPECT_NEAR(c(1, 2), 0.0025, 1e-12);
  EXPECT_NEAR(c(2, 2), 2 * 0.0025, 1e-12);
  EXPECT_NEAR(c(0, 1), 0.0, 1e-12);
}

TEST(GraphAlgebra, ComposesATurnByHand) {
  // Forward 1 m and turn left 90 degrees, then forward 1 m: the end is at (1, 1) facing +y.
  const GraphEdge e = compose_edges(edge2d(0, 1, 1, 0, pi / 2), edge2d(1, 2, 1, 0, 0), 2);
  EXPECT_NEAR(e.measurement[0], 1.0, 1e-12);
  EXPECT_NEAR(e.measurement[1], 1.0, 1e-12);
  EXPECT_NEAR(e.measurement[2], pi / 2, 1e-12);
}

TEST(GraphAlgebra, ThreeDimensionalAgreesWithTwoDimensional) {
  // The same planar chain as a 3D graph: the composed measurement and the covariance of x, y and
  // yaw agree. The 3D information is over g2o's quaternion error (half the angle): sigma_qz =
  // sigma_th / 2.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const double x1 = u(rng), y1 = u(rng), t1 = u(rng), x2 = u(rng), y2 = u(rng), t2 = u(rng);
    const GraphEdge a2 = edge2d(0, 1, x1, y1, t1), b2 = edge2d(1, 2, x2, y2, t2);
    auto lift = [](const GraphEdge& e) {
      Eigen::Matrix<double, 6, 6> info = Eigen::Matrix<double, 6, 6>::Zero();
      info(0, 0) = 1 / 0.01;
      info(1, 1) = 1 / 0.04;
      info(2, 2) = 1e4;
      info(3, 3) = info(4, 4) = 1e4;
      info(5, 5) = 1 / (0.025 * 0.025);
      return GraphEdge{e.from, e.to, g2o_pose_of(pose_of(e.measurement, 2), 3),
                       upper_triangle_of(info)};
    };
    const GraphEdge c2 = compose_edges(a2, b2, 2), c3 = compose_edges(lift(a2), lift(b2), 3);
    const Eigen::Isometry3d p2 = pose_of(c2.measurement, 2), p3 = pose_of(c3.measurement, 3);
    EXPECT_LT((p2.matrix() - p3.matrix()).norm(), 1e-12);
    const Eigen::MatrixXd s2 = covariance(c2, 2), s3 = covariance(c3, 3);
    const int idx[3] = {0, 1, 5};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        // 3D rotation error is half the angle: scale the yaw rows/columns by 2 to compare.
        const double f = (idx[r] == 5 ? 2.0 : 1.0) * (idx[c] == 5 ? 2.0 : 1.0);
        EXPECT_NEAR(f * s3(idx[r], idx[c]), s2(r, c), 2e-5) << trial << " " << r << c;
      }
    }
  }
}

TEST(GraphAlgebra, InitialGuessComposesSequentialEdges) {
  // Edges only: 0 -> 1 forward 1 and turn left 90 degrees, 1 -> 2 forward 1, a loop 0 -> 2.
  PoseGraph g = io::parse_g2o(
      "EDGE_SE2 0 1 1 0 1.5707963267948966 1 0 0 1 0 1\n"
      "EDGE_SE2 1 2 1 0 0 1 0 0 1 0 1\n"
      "EDGE_SE2 0 2 1 1 1.5707963267948966 1 0 0 1 0 1\n",
      "edges.g2o");
  EXPECT_EQ(initial_guess_from_sequential_edges(g), 3u);
  ASSERT_EQ(g.vertices.size(), 3u);
  EXPECT_EQ(g.vertices[2].id, 2);
  EXPECT_NEAR(g.vertices[1].estimate[0], 1.0, 1e-12);
  EXPECT_NEAR(g.vertices[1].estimate[2], pi / 2, 1e-12);
  EXPECT_NEAR(g.vertices[2].estimate[0], 1.0, 1e-12);
  EXPECT_NEAR(g.vertices[2].estimate[1], 1.0, 1e-12);
  // Written out, the vertices come before the edges and the file reads back to the same graph.
  const std::string text = io::format_g2o(g);
  EXPECT_EQ(text.rfind("VERTEX_SE2 0 0 0 0\n", 0), 0u) << text;
  EXPECT_EQ(io::format_g2o(io::parse_g2o(text, "again.g2o")), text);
  EXPECT_EQ(initial_guess_from_sequential_edges(g), 0u);  // already has vertices
}

TEST(GraphGating, DropsBridgesAndScalesByHand) {
  // Vertices 0..9 at phases 0.0 .. 0.9. Trusted: [0, 0.25) with G = 1 and [0.55, 0.75) with
  // G = 0.5. Kept: 0, 1, 2 (G 1) and 6, 7 (G 0.5); dropped: 3, 4, 5, 8, 9.
  const PoseGraph g = chain2d(10);
  const GatedGraph r =
      gate_graph(g, {}, tenth_phase(), table({{0.0, 0.25, 1.0}, {0.55, 0.75, 0.5}}));
  EXPECT_EQ(r.dropped_vertices, 5u);
  EXPECT_EQ(r.outside_phase_log, 0u);
  ASSERT_EQ(r.graph.vertices.size(), 5u);
  // Kept edges: 0-1, 1-2 (G 1), 6-7 (scaled by 0.5); the bridge 2 -> 6 composed of 2-3, 3-4, 4-5,
  // 5-6 (scaled by min(1, 0.5)); dropped: 2-3 .. 5-6, 7-8, 8-9 and the loop 0-9.
  EXPECT_EQ(r.bridged_edges, 1u);
  EXPECT_EQ(r.dropped_edges, 7u);
  EXPECT_EQ(r.scaled_edges, 2u);
  EXPECT_EQ(r.unbridged_gaps, 0u);
  ASSERT_EQ(r.graph.edges.size(), 4u);
  const GraphEdge& bridge = r.graph.edges[2];  // in place of the chain's first edge, 2 -> 3
  EXPECT_EQ(bridge.from, 2);
  EXPECT_EQ(bridge.to, 6);
  EXPECT_NEAR(bridge.measurement[0], 4.0, 1e-12);
  EXPECT_NEAR(bridge.measurement[1], 0.0, 1e-12);
  EXPECT_NEAR(bridge.measurement[2], 0.0, 1e-12);
  // Four unit steps, each sigma (0.1, 0.2, 0.05): var(x) = 4 * 0.01; var(th) = 4 * 0.0025;
  // var(y) = 4 * 0.04 + 0.0025 (3^2 + 2^2 + 1^2) from the heading errors 3, 2 and 1 m back;
  // all doubled by the information's scaling by 0.5.
  const Eigen::MatrixXd c = covariance(bridge, 2);
  EXPECT_NEAR(c(0, 0), 2 * 0.04, 1e-12);
  EXPECT_NEAR(c(2, 2), 2 * 0.01, 1e-12);
  EXPECT_NEAR(c(1, 1), 2 * (0.16 + 0.0025 * 14), 1e-12);
  const GraphEdge& scaled = r.graph.edges[3];
  EXPECT_EQ(scaled.from, 6);
  EXPECT_EQ(scaled.to, 7);
  EXPECT_NEAR(scaled.information[0], 0.5 / 0.01, 1e-9);
  EXPECT_NEAR(r.graph.edges[0].information[0], 1 / 0.01, 1e-9);  // G = 1: unchanged
  EXPECT_EQ(r.graph.fixed, std::vector<long long>{0});
  EXPECT_FALSE(r.fix_moved);
  EXPECT_DOUBLE_EQ(r.trust.at(6), 0.5);
}

TEST(GraphGating, MovesTheAnchorAndCountsUnbridgedGaps) {
  // Vertex 0 (the fixed one) is dropped: vertex 1 is fixed instead. Without the edge 4 -> 5 the
  // gap between 3 and 7 cannot be bridged.
  PoseGraph g = chain2d(10);
  g.edges.erase(g.edges.begin() + 4);
  g.order.clear();  // rebuilt: the erased edge shifted the indices
  for (std::size_t i = 0; i < g.vertices.size(); ++i) g.order.emplace_back('v', i);
  g.order.emplace_back('f', 0);
  for (std::size_t i = 0; i < g.edges.size(); ++i) g.order.emplace_back('e', i);
  const GatedGraph r =
      gate_graph(g, {}, tenth_phase(), table({{0.05, 0.35, 1.0}, {0.65, 0.85, 1.0}}));
  EXPECT_EQ(r.graph.vertices.size(), 5u);  // 1, 2, 3, 7, 8
  EXPECT_TRUE(r.fix_moved);
  EXPECT_EQ(r.graph.fixed, std::vector<long long>{1});
  EXPECT_EQ(r.unbridged_gaps, 1u);
  EXPECT_EQ(r.bridged_edges, 0u);
}

TEST(GraphGating, UsesVertexStampsAndDropsOutsideThePhaseLog) {
  // Stamps put vertex i at time 100 + i; the phase source knows only t <= 104.
  const PoseGraph g = chain2d(6);
  const io::VertexStamps stamps =
      io::parse_vertex_stamps("id,timestamp_s\n0,100\n1,101\n2,102\n3,103\n4,104\n5,105\n",
                              "stamps.csv", {0, 1, 2, 3, 4, 5});
  auto phase = [](double t) -> std::optional<double> {
    if (t > 104.0) return std::nullopt;
    return wrap_phase((t - 100.0) / 10.0);
  };
  const GatedGraph r = gate_graph(g, stamps, phase, table({{0.0, 1.0, 1.0}}));
  EXPECT_EQ(r.outside_phase_log, 1u);
  EXPECT_EQ(r.graph.vertices.size(), 5u);
  EXPECT_EQ(r.bridged_edges, 0u);
}

TEST(VertexStamps, ReadsTumRowsInIdOrder) {
  const auto s = io::parse_vertex_stamps(
      "# timestamp tx ty tz qx qy qz qw\n5.5 0 0 0 0 0 0 1\n6.5 0 0 0 0 0 0 1\n", "s.tum", {3, 9});
  EXPECT_DOUBLE_EQ(s.at(3), 5.5);
  EXPECT_DOUBLE_EQ(s.at(9), 6.5);
}

TEST(Replay, ReusingTheUnfilteredSideGivesTheSameResult) {
  // A graph, replayed with one table and then re-gated with another reusing the first replay:
  // identical to a fresh replay with the second table.
  ReplaySource src;
  src.graph = chain2d(10);
  Trajectory gt;
  for (int i = 0; i < 10; ++i) {
    StampedPose p;
    p.timestamp_s = i;
    p.position.x() = i + 0.01 * (i % 3);
    gt.poses.push_back(p);
  }
  const auto phase = tenth_phase();
  const Replay first = run_replay(src, phase, table({{0.0, 0.5, 1.0}}), &gt);
  const TrustTable second = table({{0.2, 0.9, 0.5}});
  const Replay reused = run_replay(src, phase, second, &gt, 0.02, &first);
  const Replay fresh = run_replay(src, phase, second, &gt);
  EXPECT_EQ(reused.kept, fresh.kept);
  EXPECT_EQ(reused.trust, fresh.trust);
  EXPECT_EQ(reused.filtered.edges, fresh.filtered.edges);
  ASSERT_TRUE(reused.unfiltered.ate && fresh.unfiltered.ate && fresh.filtered.ate);
  EXPECT_EQ(reused.unfiltered.ate->summary.rmse_m, fresh.unfiltered.ate->summary.rmse_m);
  EXPECT_EQ(reused.filtered.ate->summary.rmse_m, fresh.filtered.ate->summary.rmse_m);
  EXPECT_EQ(fresh.kept, (std::vector<std::size_t>{2, 3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(fresh.bridged_edges, 0u);
}

TEST(Replay, ABridgeIsSequentialInTheReviewAndTheLoopIsNot) {
  // Kept 0, 1, 2 and 6, 7 (as in DropsBridgesAndScalesByHand, all G = 1): the bridge 2 -> 6 joins
  // poses next to each other in time; the unfiltered loop 0 -> 9 is a loop.
  ReplaySource src;
  src.graph = chain2d(10);
  const Replay r =
      run_replay(src, tenth_phase(), table({{0.0, 0.25, 1.0}, {0.55, 0.75, 1.0}}), nullptr);
  ASSERT_EQ(r.filtered.edges.size(), 4u);
  EXPECT_EQ(r.filtered.loop, (std::vector<bool>{false, false, false, false}));
  EXPECT_EQ(r.filtered.edges[2], (std::pair<std::size_t, std::size_t>{2, 3}));
  EXPECT_TRUE(r.unfiltered.loop.back());
  EXPECT_NEAR(r.filtered.path_length_m, 7.0, 1e-12);  // x = 0, 1, 2, 6, 7
}
