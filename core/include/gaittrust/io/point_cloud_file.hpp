#pragma once
// Coloured point clouds as PLY (the simulation's maps): `element vertex N` with x y z and uchar
// red green blue properties, in that order. ASCII (float x y z), or binary_little_endian /
// binary_big_endian (x y z float or double; VTK's vtkPLYWriter header lines `obj_info` and an
// empty `element face 0` are accepted). Errors name the file and the line (header, ASCII rows)
// or the point and byte (binary rows).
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
// ASCII or binary, told by the `format` line.
ColoredPoints parse_ply(std::string_view bytes, const std::string& source);
ColoredPoints read_ply_file(const std::string& path);

}  // namespace gaittrust::io
