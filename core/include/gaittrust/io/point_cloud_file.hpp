#pragma once
// Coloured point clouds as ASCII PLY (the simulation's maps): `element vertex N` with float x y z
// and uchar red green blue properties, in that order. Errors name the file and line.
#include <Eigen/Core>
#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace gaittrust::io {

struct ColoredPoints {
  std::vector<Eigen::Vector3d> positions;
  std::vector<std::array<unsigned char, 3>> colors;
};

ColoredPoints parse_ply_ascii(std::string_view text, const std::string& source);
ColoredPoints read_ply_file(const std::string& path);

}  // namespace gaittrust::io
