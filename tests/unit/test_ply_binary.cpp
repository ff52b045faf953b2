// Binary PLY point clouds (VTK's vtkPLYWriter in binary mode): little- and big-endian, float and
// double coordinates, VTK's header lines, and strict, bounded errors.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <gaittrust/error.hpp>
#include <gaittrust/io/point_cloud_file.hpp>

#include "../support/scratch_files.hpp"

using namespace gaittrust;

namespace {

std::string ply_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

template <typename T>
void put(std::string& out, T v, bool little) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));  // this machine is little-endian
  for (std::size_t i = 0; i < sizeof(T); ++i) {
    out += b[little ? i : sizeof(T) - 1 - i];
  }
}

// What vtkPLYWriter writes for a point cloud with colours (binary, float coordinates).
std::string vtk_header(const std::string& format, std::size_t n,
                       const std::string& type = "float") {
  return "ply\nformat " + format +
         " 1.0\ncomment VTK generated PLY File\nobj_info vtkPolyData points "
         "and polygons: vtk4.0\nelement vertex " +
         std::to_string(n) + "\nproperty " + type + " x\nproperty " + type + " y\nproperty " +
         type +
         " z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nelement face 0\n"
         "property list uchar int vertex_indices\nend_header\n";
}

template <typename T>
std::string rows(const std::vector<std::array<double, 6>>& pts, bool little) {
  std::string out;
  for (const auto& p : pts) {
    for (int k = 0; k < 3; ++k) {
      put<T>(out, static_cast<T>(p[k]), little);
    }
    for (int k = 3; k < 6; ++k) {
      out += static_cast<char>(static_cast<unsigned char>(p[k]));
    }
  }
  return out;
}

const std::vector<std::array<double, 6>> kPoints = {
    {1.5, -2.25, 3.0, 10, 200, 255}, {0.0, 0.5, -0.125, 0, 1, 2}, {100.0, 7.0, 8.0, 128, 0, 64}};

void expect_points(const io::ColoredPoints& c) {
  ASSERT_EQ(c.positions.size(), kPoints.size());
  for (std::size_t i = 0; i < kPoints.size(); ++i) {
    EXPECT_EQ(c.positions[i], Eigen::Vector3d(kPoints[i][0], kPoints[i][1], kPoints[i][2]));
    EXPECT_EQ(c.colors[i],
              (std::array<unsigned char, 3>{static_cast<unsigned char>(kPoints[i][3]),
                                            static_cast<unsigned char>(kPoints[i][4]),
                                            static_cast<unsigned char>(kPoints[i][5])}));
  }
}

}  // namespace

TEST(PlyBinary, ReadsVtksLittleAndBigEndianFloatAndDouble) {
  expect_points(
      io::parse_ply(vtk_header("binary_little_endian", 3) + rows<float>(kPoints, true), "m.ply"));
  expect_points(
      io::parse_ply(vtk_header("binary_big_endian", 3) + rows<float>(kPoints, false), "m.ply"));
  expect_points(io::parse_ply(
      vtk_header("binary_little_endian", 3, "double") + rows<double>(kPoints, true), "m.ply"));
  // The ASCII form still reads through the same entry point.
  const std::string ascii =
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty "
      "float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n1 2 3 4 "
      "5 6\n";
  EXPECT_EQ(io::parse_ply(ascii, "a.ply").positions.size(), 1u);
  // Zero points, and a file read from disk.
  EXPECT_TRUE(io::parse_ply(vtk_header("binary_little_endian", 0), "e.ply").positions.empty());
  const auto path = test_support::scratch() / "binary.ply";
  std::ofstream(path, std::ios::binary)
      << vtk_header("binary_little_endian", 3) + rows<float>(kPoints, true);
  expect_points(io::read_ply_file(path.string()));
}

TEST(PlyBinary, BadFilesAreErrorsNamingTheLineOrPoint) {
  const std::string h = vtk_header("binary_little_endian", 3);
  const std::string body = rows<float>(kPoints, true);
  std::string nan_body = body;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(&nan_body[15 + 4], &nan, 4);  // point 1's y
  std::string huge = h;
  huge.replace(huge.find("vertex 3"), 8, "vertex 100000000000");
  std::string faces = h;
  faces.replace(faces.find("face 0"), 6, "face 2");
  std::string type = h;
  type.replace(type.find("uchar red"), 9, "float red");
  std::string order = h;
  order.replace(order.find("uchar red"), 9, "uchar grn");
  const std::pair<std::string, std::string> cases[] = {
      {h + body.substr(0, body.size() - 1), "m.ply: line 5: expected at most 2 points"},
      {h + body + "x",
       "m.ply: byte " + std::to_string(h.size() + 45) + ": expected the end of the file"},
      {h + nan_body,
       "m.ply: point 1 (byte " + std::to_string(h.size() + 19) + "): expected finite"},
      {huge + body, "m.ply: line 5: expected at most 3 points"},
      {faces + body, "m.ply: line 12: expected 'element face 0'"},
      {type + body, "m.ply: line 9: expected 'property float|double x|y|z'"},
      {order + body, "m.ply: line 14: expected the properties x y z red green blue"},
      {"ply\nformat binary_little_endian 2.0\n",
       "m.ply: line 2: expected 'format binary_little_endian 1.0'"},
      {"ply\nformat binary_little_endian 1.0\nelement vertex 1\n",
       "m.ply: line 4: expected a header"},
      {"ply\nformat binary_little_endian 1.0\nbogus\nend_header\n",
       "m.ply: line 3: expected a PLY header line"},
  };
  for (const auto& [bytes, want] : cases) {
    const std::string got = ply_error_of([&b = bytes] { io::parse_ply(b, "m.ply"); });
    EXPECT_NE(got.find(want), std::string::npos) << "want: " << want << "\ngot:  " << got;
  }
}

TEST(PlyBinary, AFileLongerThanItsHeaderStopsReadingOncePast) {
  // A header that declares 1 point, then far more bytes (a stand-in for /dev/zero after a header):
  // read_ply_file stops past the declared 15 bytes with an error naming the file.
  const auto path = test_support::scratch() / "long.ply";
  {
    std::ofstream out(path, std::ios::binary);
    out << vtk_header("binary_little_endian", 1);
    out << std::string(1 << 20, '\0');
  }
  const std::string got = ply_error_of([&] { io::read_ply_file(path.string()); });
  EXPECT_NE(got.find(path.string()), std::string::npos) << got;
  EXPECT_NE(got.find("bytes as its header declares"), std::string::npos) << got;
  // An ASCII file with a NUL byte is text that is not text.
  const auto bad = test_support::scratch() / "nul.ply";
  static const char kNul[] =
      "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty "
      "float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n\0\n";
  std::ofstream(bad, std::ios::binary) << std::string(kNul, sizeof kNul - 1);
  EXPECT_NE(ply_error_of([&] { io::read_ply_file(bad.string()); }).find("NUL"), std::string::npos);
}
