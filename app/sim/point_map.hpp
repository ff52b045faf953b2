#pragma once
// A coloured point map fused from RGB-D frames and their estimated poses, voxel-downsampled
// (each voxel keeps the mean position and colour of the points that fell in it), written as PLY.
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <unordered_map>
#include <vector>

namespace gaittrust::sim {

class PointMap {
 public:
  explicit PointMap(double voxel_m) : voxel_m_(voxel_m) {}
  void add(const Eigen::Vector3d& p, const std::array<unsigned char, 3>& rgb);
  struct Point {
    Eigen::Vector3d position;
    std::array<unsigned char, 3> rgb;
  };
  // The downsampled points, in a fixed order (by voxel index), so the output is reproducible.
  std::vector<Point> points() const;
  std::string format_ply() const;

 private:
  struct Cell {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double r = 0, g = 0, b = 0;
    long long n = 0;
  };
  double voxel_m_;
  std::unordered_map<long long, Cell> cells_;
};

}  // namespace gaittrust::sim
