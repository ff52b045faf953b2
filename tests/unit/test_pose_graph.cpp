// g2o pose graphs: counts on every shipped graph (against a plain scan in the test),
// write-then-read identity with unknown tags and FIX, and bad input naming the file and line.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <gaittrust/error.hpp>
#include <gaittrust/io/g2o_file.hpp>
#include <gaittrust/io/vertex_stamps.hpp>
#include <gaittrust/slam/vertex_trajectory.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <sstream>

#include "../support/shared_helpers.hpp"

using namespace gaittrust;

using test_support::kTestData;

namespace {

// Counts by reading the file's tags and ids with plain stream extraction, not our reader.
struct Scan {
  long long vertices = 0, edges = 0, sequential = 0;
};
Scan scan(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  Scan s;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string tag;
    long long i = 0, j = 0;
    ls >> tag;
    if (tag.rfind("VERTEX", 0) == 0) ++s.vertices;
    if (tag.rfind("EDGE", 0) == 0 && (ls >> i >> j)) {
      ++s.edges;
      s.sequential += j == i + 1;
    }
  }
  return s;
}

}  // namespace

TEST(PoseGraph, InfoCountsEveryShippedGraph) {
  struct Expected {
    const char* file;
    int dimension;
    long long vertices, edges;
  };
  // Sizes from shared/data/README.md and the source repositories.
  for (const Expected& e :
       {Expected{"sphere2500.g2o", 3, 2500, 4949}, Expected{"intel.g2o", 2, 1728, 2512},
        Expected{"MIT.g2o", 2, 808, 827}, Expected{"tinyGrid3D.g2o", 3, 9, 11},
        Expected{"smallGrid3D.g2o", 3, 125, 297}, Expected{"pose3example.txt", 3, 5, 6},
        Expected{"pose2example.txt", 2, 11, 12}}) {
    const GraphInfo i = graph_info(io::read_g2o_file(kTestData + e.file));
    const Scan s = scan(kTestData + e.file);
    EXPECT_EQ(i.dimension, e.dimension) << e.file;
    EXPECT_EQ(i.vertices, e.vertices) << e.file;
    EXPECT_EQ(i.edges, e.edges) << e.file;
    EXPECT_EQ(s.vertices, e.vertices) << e.file;
    EXPECT_EQ(i.sequential_edges, s.sequential) << e.file;
    EXPECT_EQ(i.loop_edges, e.edges - s.sequential) << e.file;
    EXPECT_EQ(i.fixed, 0) << e.file;
    EXPECT_TRUE(i.ignored_tags.empty()) << e.file;
  }
}

TEST(PoseGraph, WriteThenReadIsIdentical) {
  for (const char* f :
       {"sphere2500.g2o", "intel.g2o", "MIT.g2o", "pose3example.txt", "pose2example.txt"}) {
    const PoseGraph g = io::read_g2o_file(kTestData + f);
    const std::string text = io::format_g2o(g);
    const PoseGraph back = io::parse_g2o(text, "mem");
    EXPECT_EQ(io::format_g2o(back), text) << f;
    ASSERT_EQ(back.vertices.size(), g.vertices.size());
    ASSERT_EQ(back.edges.size(), g.edges.size());
    for (std::size_t k = 0; k < g.edges.size(); ++k) {
      EXPECT_EQ(back.edges[k].measurement, g.edges[k].measurement);
      EXPECT_EQ(back.edges[k].information, g.edges[k].information);
    }
  }
}

TEST(PoseGraph, UnknownTagsAndFixAreKeptAndReported) {
  const std::string text =
      "VERTEX_SE2 0 0 0 0\nFIX 0\nPARAMS_FOO 1 2 3\nVERTEX_SE2 1 1 0 0.1\nEDGE_SE2 0 1 1 0 0.1 1 0 "
      "0 1 0 1\n"
      "VERTEX_XY 7 1 2\nPARAMS_FOO 4\n";
  const PoseGraph g = io::parse_g2o(text, "t.g2o");
  const GraphInfo i = graph_info(g);
  EXPECT_EQ(i.fixed, 1);
  EXPECT_EQ(i.ignored_tags.at("PARAMS_FOO"), 2);
  EXPECT_EQ(i.ignored_tags.at("VERTEX_XY"), 1);
  EXPECT_EQ(i.vertices, 2);
  EXPECT_EQ(io::format_g2o(g), text);  // every line, in order, unknown ones verbatim
}

TEST(PoseGraph, RewriteIsStableWithCarriageReturnsAndComments) {
  // Found by fuzz_g2o_reader: an unknown line ending in several '\r' lost one per rewrite, so
  // write-then-read was not the identity. Comments are kept too.
  const std::string text = "# a comment \r\r\nVERTEX_SE2 0 0 0 0\r\nPARAMS_X 1\r\r\r\n";
  const PoseGraph g = io::parse_g2o(text, "cr.g2o");
  const std::string once = io::format_g2o(g);
  EXPECT_EQ(once, "# a comment\nVERTEX_SE2 0 0 0 0\nPARAMS_X 1\n");
  EXPECT_EQ(io::format_g2o(io::parse_g2o(once, "cr.g2o")), once);
  EXPECT_EQ(graph_info(g).ignored_tags.size(), 1u);
}

TEST(PoseGraph, EdgesOnlyGraphCountsTheVerticesItsEdgesName) {
  const PoseGraph g = io::parse_g2o(
      "EDGE_SE2 0 1 1 0 0 1 0 0 1 0 1\nEDGE_SE2 1 2 1 0 0 1 0 0 1 0 1\nEDGE_SE2 0 2 2 0 0 1 0 0 1 "
      "0 1\n",
      "e.g2o");
  const GraphInfo i = graph_info(g);
  EXPECT_EQ(i.vertices, 3);
  EXPECT_EQ(i.sequential_edges, 2);
  EXPECT_EQ(i.loop_edges, 1);
}

TEST(PoseGraph, BadInputNamesFileAndLine) {
  const std::string v = "VERTEX_SE3:QUAT 0 0 0 0 0 0 0 1\n";
  const std::string info21 = " 1 0 0 0 0 0 1 0 0 0 0 1 0 0 0 1 0 0 1 0 1";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "line 1"},
      {"# nothing\n", "line 1"},
      {"VERTEX_SE3:QUAT 0 0 0 0 0 0 0\n", "line 1"},
      {"VERTEX_SE3:QUAT 0 0 0 nan 0 0 0 1\n", "line 1"},
      {"VERTEX_SE3:QUAT 0 0 0 0 0 0 0 0\n", "line 1"},
      {"VERTEX_SE3:QUAT -1 0 0 0 0 0 0 1\n", "line 1"},
      {"VERTEX_SE3:QUAT x 0 0 0 0 0 0 1\n", "line 1"},
      {v + v, "line 2"},
      {v + "VERTEX_SE2 1 0 0 0\n", "line 2"},
      {v + "EDGE_SE3:QUAT 0 5 0 0 0 0 0 0 1" + info21 + "\n", "line 2"},
      {v + "EDGE_SE3:QUAT 0 0 0 0 0 0 0 0 1 1 0\n", "line 2"},
      {v + "EDGE_SE3:QUAT 0 0 0 0 0 0 0 0 0" + info21 + "\n", "line 2"},
      {v + "FIX\n", "line 2"},
      {"EDGE_SE2 0 1 1 0 0 1 0 0 1 0 inf\n", "line 1"},
  };
  for (const auto& [text, where] : cases) {
    std::string msg = "(no error)";
    try {
      io::parse_g2o(text, "bad.g2o");
    } catch (const InputError& e) {
      msg = e.what();
    }
    EXPECT_EQ(msg.rfind("bad.g2o: " + where, 0), 0u) << text << " -> " << msg;
    EXPECT_NE(msg.find("expected"), std::string::npos) << msg;
  }
}

TEST(VertexStamps, BadInputNamesFileAndLine) {
  const std::vector<long long> ids{0, 1};
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "line 1"},
      {"id,timestamp_s\n", "line 1"},
      {"0,1\n1\n", "line 2"},
      {"0,1\n1,nan\n", "line 2"},
      {"0,1\n0,2\n", "line 2"},
      {"0,1\nx,2\n", "line 2"},
      {"0,1\n1,2,3\n", "line 2"},
      {"1 0 0 0 0 0 0 1\n2 0 0 0 0 0 0 1\n3 0 0 0 0 0 0 1\n", "line 3"},
      {"1 0 0 0 0 0 0 1\n", "line 1"},
      {"1 0 0 0 0 0 0 1\n2 0 0 0\n", "line 2"},
  };
  for (const auto& [text, where] : cases) {
    std::string msg = "(no error)";
    try {
      io::parse_vertex_stamps(text, "bad.stamps", ids);
    } catch (const InputError& e) {
      msg = e.what();
    }
    EXPECT_EQ(msg.rfind("bad.stamps: " + where, 0), 0u) << text << " -> " << msg;
    EXPECT_NE(msg.find("expected"), std::string::npos) << msg;
  }
}

TEST(StampedPose, FromAnIsometryAndBack) {
  Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
  x.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  x.translation() = Eigen::Vector3d(1.5, -2.0, 0.25);
  const StampedPose p = stamped_pose(3.25, x);
  EXPECT_EQ(p.timestamp_s, 3.25);
  EXPECT_EQ(p.position, x.translation());
  EXPECT_NEAR(p.orientation.norm(), 1.0, 1e-15);
  EXPECT_TRUE(p.isometry().isApprox(x, 1e-14));
}

TEST(VertexTrajectory, VerticesInTimeOrderAtTheirPoses) {
  const PoseGraph g = io::parse_g2o(
      "VERTEX_SE3:QUAT 0 1 2 3 0 0 0 1\nVERTEX_SE3:QUAT 1 4 5 6 0 0 0.6 0.8\n", "two.g2o");
  const Trajectory t = vertex_trajectory(g, {{0, 2.0}, {1, 1.0}});
  ASSERT_EQ(t.poses.size(), 2u);
  EXPECT_EQ(t.poses[0].timestamp_s, 1.0);
  EXPECT_EQ(t.poses[0].position, Eigen::Vector3d(4, 5, 6));
  EXPECT_NEAR(t.poses[0].orientation.angularDistance(Eigen::Quaterniond(0.8, 0, 0, 0.6)), 0.0,
              1e-12);
  EXPECT_EQ(t.poses[1].timestamp_s, 2.0);
  EXPECT_EQ(t.poses[1].position, Eigen::Vector3d(1, 2, 3));
}
