// The simulation's point map: voxel downsampling by hand, a fixed output order, PLY that core's
// reader reads back.
#include <gtest/gtest.h>

#include <gaittrust/io/point_cloud_file.hpp>

#include "sim/point_map.hpp"

using gaittrust::sim::PointMap;

TEST(PointMap, EachVoxelKeepsTheMeanOfItsPoints) {
  PointMap m(0.02);
  m.add({0.001, 0.001, 0.001}, {10, 20, 30});
  m.add({0.019, 0.009, 0.011}, {20, 40, 61});      // the same 2 cm voxel
  m.add({0.021, 0.001, 0.001}, {0, 0, 0});         // the next one along x
  m.add({-0.001, 0.001, 0.001}, {255, 255, 255});  // below 0: the voxel before
  const auto pts = m.points();
  ASSERT_EQ(pts.size(), 3u);
  // Ordered by voxel index: x = -1, 0, 1.
  EXPECT_TRUE(pts[0].position.isApprox(Eigen::Vector3d(-0.001, 0.001, 0.001)));
  EXPECT_TRUE(pts[1].position.isApprox(Eigen::Vector3d(0.01, 0.005, 0.006)));
  EXPECT_EQ(pts[1].rgb, (std::array<unsigned char, 3>{15, 30, 46}));  // 45.5 rounds up
  EXPECT_TRUE(pts[2].position.isApprox(Eigen::Vector3d(0.021, 0.001, 0.001)));
}

TEST(PointMap, OrderDoesNotDependOnInsertion) {
  std::vector<Eigen::Vector3d> ps;
  for (int i = 0; i < 200; ++i) ps.emplace_back(0.37 * i - 30.0, std::sin(i) * 2.0, 0.01 * (i % 7));
  PointMap a(0.05), b(0.05);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    a.add(ps[i], {1, 2, 3});
    b.add(ps[ps.size() - 1 - i], {1, 2, 3});
  }
  EXPECT_EQ(a.format_ply(), b.format_ply());
}

TEST(PointMap, PlyReadsBackAtFourDecimals) {
  PointMap m(0.1);
  m.add({1.23456, -2.0, 0.5}, {1, 2, 3});
  m.add({5.0, 5.0, 5.0}, {250, 0, 9});
  const auto back = gaittrust::io::parse_ply_ascii(m.format_ply(), "map.ply");
  const auto pts = m.points();
  ASSERT_EQ(back.positions.size(), pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_LT((back.positions[i] - pts[i].position).cwiseAbs().maxCoeff(), 0.5e-4 + 1e-12);
    EXPECT_EQ(back.colors[i], pts[i].rgb);
  }
}
