#include "sim/point_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gaittrust::sim {

namespace {

// 21 bits a coordinate (a +-10 km box at 1 cm voxels): one 64-bit key a voxel.
long long voxel_key(const Eigen::Vector3d& p, double voxel_m) {
  auto c = [&](double v) {
    return (static_cast<long long>(std::floor(v / voxel_m)) + (1LL << 20)) & ((1LL << 21) - 1);
  };
  return (c(p.x()) << 42) | (c(p.y()) << 21) | c(p.z());
}

}  // namespace

void PointMap::add(const Eigen::Vector3d& p, const std::array<unsigned char, 3>& rgb) {
  Cell& cell = cells_[voxel_key(p, voxel_m_)];
  cell.sum += p;
  cell.r += rgb[0];
  cell.g += rgb[1];
  cell.b += rgb[2];
  ++cell.n;
}

std::vector<PointMap::Point> PointMap::points() const {
  std::vector<std::pair<long long, const Cell*>> cells;
  cells.reserve(cells_.size());
  for (const auto& [key, cell] : cells_) {
    cells.emplace_back(key, &cell);
  }
  std::sort(cells.begin(), cells.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Point> out;
  out.reserve(cells.size());
  for (const auto& [key, c] : cells) {
    const double n = static_cast<double>(c->n);
    auto ch = [n](double v) { return static_cast<unsigned char>(std::lround(v / n)); };
    out.push_back({c->sum / n, {ch(c->r), ch(c->g), ch(c->b)}});
  }
  return out;
}

std::string PointMap::format_ply() const {
  const auto pts = points();
  std::string out =
      "ply\nformat ascii 1.0\ncomment gaittrust simulated Kinect map\nelement vertex " +
      std::to_string(pts.size()) +
      "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\n"
      "property uchar green\nproperty uchar blue\nend_header\n";
  char line[96];
  for (const auto& p : pts) {
    std::snprintf(line, sizeof line, "%.4f %.4f %.4f %d %d %d\n", p.position.x(), p.position.y(),
                  p.position.z(), p.rgb[0], p.rgb[1], p.rgb[2]);
    out += line;
  }
  return out;
}

}  // namespace gaittrust::sim
