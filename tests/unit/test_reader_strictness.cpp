// The data readers (trajectories, g2o graphs, phase logs, vertex stamps, PLY maps) accept exactly
// their formats: every number finite and in range, every row exactly as wide as declared, the file
// read to its end, declared counts checked before anything is reserved, and a UTF-8 byte-order
// mark accepted by the text entry points as by the file readers.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <gaittrust/error.hpp>
#include <gaittrust/io/g2o_file.hpp>
#include <gaittrust/io/phase_log_file.hpp>
#include <gaittrust/io/point_cloud_file.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/io/vertex_stamps.hpp>
#include <limits>
#include <string>

#include "../support/scratch_files.hpp"

using namespace gaittrust;

namespace {

const std::string kBom = "\xEF\xBB\xBF";

// The message of the InputError `f` throws; fails the test if it throws anything else or nothing.
std::string strict_input_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected an InputError, got: " << e.what();
    return "";
  }
  ADD_FAILURE() << "expected an InputError, got none";
  return "";
}

#define EXPECT_INPUT_ERROR_AT(call, where)                      \
  do {                                                          \
    const std::string m = strict_input_error_of([&] { call; }); \
    EXPECT_NE(m.find(where), std::string::npos) << m;           \
  } while (0)

const std::string kPlyHeader =
    "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
    "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
    "end_header\n";  // 10 lines

}  // namespace

// ---- phase logs ----

TEST(PhaseLogReader, TimesWhoseDifferenceOverflowsAreRejectedWithTheirLine) {
  // -1e308 .. 1e308 spans more than the largest double: the phase between them was NaN.
  EXPECT_INPUT_ERROR_AT(io::parse_phase_log("timestamp_s,phase\n-1e308,0.1\n1e308,0.2\n", "p.csv"),
                        "p.csv: line 2");
}

TEST(PhaseLogReader, TimesBeyondTheDocumentedRangeAreRejected) {
  EXPECT_INPUT_ERROR_AT(io::parse_phase_log("timestamp_s,phase\n0,0.1\n1e13,0.2\n", "p.csv"),
                        "p.csv: line 3");
  EXPECT_NO_THROW(io::parse_phase_log("timestamp_s,phase\n-1e12,0.1\n1e12,0.2\n", "p.csv"));
}

TEST(PhaseLogReader, PhaseAtIsNeverNaN) {
  // A log built in code is not range-checked; phase_at still gives a phase in [0, 1) or none.
  PhaseLog log;
  log.timestamp_s = {-1e308, 1e308};
  log.unwrapped_phase = {0.1, 0.3};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double t : {-1e308, -9e307, 0.0, 9e307, 1e308, nan, inf, -inf}) {
    const auto p = log.phase_at(t);
    if (p) {
      EXPECT_TRUE(*p >= 0.0 && *p < 1.0) << "t = " << t << ": " << *p;
    }
  }
  EXPECT_NEAR(*log.phase_at(0.0), 0.2, 1e-12);
  EXPECT_NEAR(*log.phase_at(9e307), 0.2 + 0.1 * 0.9, 1e-12);
  EXPECT_FALSE(log.phase_at(nan).has_value());
}

// ---- vertex stamps ----

TEST(VertexStampsReader, EveryTokenOfATumRowIsAFiniteNumber) {
  const std::vector<long long> ids{0, 1};
  EXPECT_INPUT_ERROR_AT(io::parse_vertex_stamps("0 a b c d e f g\n1 a b c d e f g\n", "s.tum", ids),
                        "s.tum: line 1");
  EXPECT_INPUT_ERROR_AT(
      io::parse_vertex_stamps("0 0 0 0 0 0 0 1\n1 0 0 nan 0 0 0 1\n", "s.tum", ids),
      "s.tum: line 2");
  const auto s = io::parse_vertex_stamps("0 0 0 0 0 0 0 1\n1.5 0 0 0 0 0 0 1\n", "s.tum", ids);
  EXPECT_EQ(s.at(1), 1.5);
}

TEST(VertexStampsReader, AnIdTheGraphLacksIsAnErrorNamingItsLine) {
  const std::vector<long long> ids{0, 1, 5};
  EXPECT_INPUT_ERROR_AT(io::parse_vertex_stamps("0 1\n1 2\n5 3\n7 4\n", "s.txt", ids),
                        "s.txt: line 4");
  EXPECT_INPUT_ERROR_AT(
      io::parse_vertex_stamps("id,timestamp_s\n0,1\n-3,2\n1,3\n5,4\n", "s.txt", ids),
      "s.txt: line 3");
  EXPECT_EQ(io::parse_vertex_stamps("5 3\n0 1\n1 2\n", "s.txt", ids).at(5), 3.0);
  // A whole run's stamps for a gated graph (graph convert) are no error there.
  EXPECT_EQ(io::parse_vertex_stamps("0 1\n1 2\n5 3\n7 4\n", "s.txt", ids, true).size(), 4u);
}

TEST(VertexStampsReader, AGarbageFirstLineIsNotTakenForAHeader) {
  const std::vector<long long> ids{0, 1};
  EXPECT_INPUT_ERROR_AT(io::parse_vertex_stamps("x 1 2\n0 1\n1 2\n", "s.txt", ids),
                        "s.txt: line 1");
  EXPECT_NO_THROW(io::parse_vertex_stamps("id,timestamp_s\n0 1\n1 2\n", "s.txt", ids));
  EXPECT_NO_THROW(io::parse_vertex_stamps(
      "timestamp tx ty tz qx qy qz qw\n0 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n", "s.tum", ids));
}

TEST(VertexStampsReader, TimeStampsBeyondTheDocumentedRangeAreRejected) {
  const std::vector<long long> ids{0, 1};
  EXPECT_INPUT_ERROR_AT(io::parse_vertex_stamps("0 1\n1 1e300\n", "s.txt", ids), "s.txt: line 2");
  EXPECT_INPUT_ERROR_AT(
      io::parse_vertex_stamps("0 0 0 0 0 0 0 1\n-1e13 0 0 0 0 0 0 1\n", "s.tum", ids),
      "s.tum: line 2");
}

// ---- PLY ----

TEST(PlyReader, ARowHasExactlyTheDeclaredProperties) {
  EXPECT_INPUT_ERROR_AT(
      io::parse_ply_ascii(kPlyHeader + "0 0 0 1 2 3 junk\n1 1 1 4 5 6\n", "m.ply"),
      "m.ply: line 11");
  EXPECT_INPUT_ERROR_AT(io::parse_ply_ascii(kPlyHeader + "0 0 0 1 2 3\n1 1 1 4 5 6 7\n", "m.ply"),
                        "m.ply: line 12");
}

TEST(PlyReader, NothingButBlankLinesMayFollowTheDeclaredPoints) {
  EXPECT_INPUT_ERROR_AT(
      io::parse_ply_ascii(kPlyHeader + "0 0 0 1 2 3\n1 1 1 4 5 6\n2 2 2 7 8 9\n", "m.ply"),
      "m.ply: line 13");
  const auto cloud = io::parse_ply_ascii(kPlyHeader + "0 0 0 1 2 3\n1 1 1 4 5 6\n\n \n", "m.ply");
  EXPECT_EQ(cloud.positions.size(), 2u);
}

TEST(PlyReader, ADeclaredCountTheBytesCannotHoldIsAnInputErrorBeforeReserving) {
  std::string header = kPlyHeader;
  header.replace(header.find("vertex 2"), 8, "vertex 1000000000000");
  EXPECT_INPUT_ERROR_AT(io::parse_ply_ascii(header + "0 0 0 1 2 3\n", "m.ply"), "m.ply: line 3");
  // As many points as the bytes can hold, at 12 bytes the shortest row, still reads.
  std::string two = kPlyHeader + "0 0 0 1 2 3\n1 1 1 4 5 6\n";
  EXPECT_EQ(io::parse_ply_ascii(two, "m.ply").positions.size(), 2u);
}

// ---- trajectories ----

TEST(TrajectoryReader, AKittiRotationWhoseDeterminantIsNotANumberIsRejected) {
  // Its determinant is inf - inf: NaN compared false against the tolerance and was accepted.
  const std::string row = "1e308 1e308 0 0 1e308 1e308 0 0 0 0 1 0\n";
  EXPECT_INPUT_ERROR_AT(io::parse_trajectory(row, "k.txt"), "k.txt: line 1");
}

TEST(TrajectoryReader, AQuaternionWhoseLengthOverflowsIsRejected) {
  // Its norm is inf, so normalising gave the zero quaternion (no rotation at all).
  EXPECT_INPUT_ERROR_AT(io::parse_trajectory("0 0 0 0 1e200 1e200 1e200 1e200\n", "t.tum"),
                        "t.tum: line 1");
}

TEST(TrajectoryReader, TimeStampsBeyondTheDocumentedRangeAreRejected) {
  EXPECT_INPUT_ERROR_AT(io::parse_trajectory("0 0 0 0 0 0 0 1\n1e308 0 0 0 0 0 0 1\n", "t.tum"),
                        "t.tum: line 2");
}

TEST(TrajectoryReader, TrailingTokensAndNonFiniteNumbersAreRejected) {
  EXPECT_INPUT_ERROR_AT(io::parse_trajectory("0 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1 junk\n", "t.tum"),
                        "t.tum: line 2");
  EXPECT_INPUT_ERROR_AT(io::parse_trajectory("0 0 0 0 0 0 0 1\n1 0 inf 0 0 0 0 1\n", "t.tum"),
                        "t.tum: line 2");
}

// ---- g2o ----

TEST(G2oReader, AQuaternionWhoseLengthOverflowsIsRejected) {
  EXPECT_INPUT_ERROR_AT(io::parse_g2o("VERTEX_SE3:QUAT 0 0 0 0 1e200 1e200 1e200 1e200\n", "g.g2o"),
                        "g.g2o: line 1");
}

TEST(G2oReader, TrailingTokensAndNonFiniteNumbersAreRejected) {
  EXPECT_INPUT_ERROR_AT(io::parse_g2o("VERTEX_SE2 0 0 0 0 junk\n", "g.g2o"), "g.g2o: line 1");
  EXPECT_INPUT_ERROR_AT(io::parse_g2o("VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 nan 0 0\n", "g.g2o"),
                        "g.g2o: line 2");
  EXPECT_INPUT_ERROR_AT(io::parse_g2o("VERTEX_SE2 0 0 0 0\nFIX 0 x\n", "g.g2o"), "g.g2o: line 2");
}

// ---- a byte-order mark, on every reader's text entry point and file reader ----

TEST(ByteOrderMark, TrajectoryTextAndFile) {
  const std::string text = "0 0 0 0 0 0 0 1\n1 1 0 0 0 0 0 1\n";
  EXPECT_EQ(io::parse_trajectory(kBom + text, "t.tum").poses.size(), 2u);
  const auto path = test_support::scratch() / "bom.tum";
  std::ofstream(path) << kBom << text;
  EXPECT_EQ(io::read_trajectory_file(path.string()).poses.size(), 2u);
}

TEST(ByteOrderMark, G2oTextAndFile) {
  const std::string text = "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\n";
  EXPECT_TRUE(io::looks_like_g2o(kBom + text));
  const auto g = io::parse_g2o(kBom + text, "g.g2o");
  EXPECT_EQ(g.vertices.size(), 2u);
  EXPECT_TRUE(g.other_lines.empty());  // the mark is not kept as a line of its own
  const auto path = test_support::scratch() / "bom.g2o";
  std::ofstream(path) << kBom << text;
  EXPECT_EQ(io::read_g2o_file(path.string()).vertices.size(), 2u);
}

// Several marks: all dropped, so a graph read and written reads back the same (the g2o fuzz
// target's crash, 2026-12-22: the second mark stayed on the first line, the writer wrote it
// first, and the next read dropped it).
TEST(ByteOrderMark, RepeatedMarksAreAllDroppedSoAWrittenGraphReadsBackTheSame) {
  const std::string text = "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\n";
  EXPECT_TRUE(io::looks_like_g2o(kBom + kBom + text));
  const auto g = io::parse_g2o(kBom + kBom + kBom + text, "g.g2o");
  EXPECT_EQ(g.vertices.size(), 2u);
  EXPECT_TRUE(g.other_lines.empty());
  const auto odd = io::parse_g2o(kBom + kBom + "SOME_TAG 1 2\n" + text, "g.g2o");
  const std::string once = io::format_g2o(odd);
  EXPECT_EQ(once.rfind("SOME_TAG 1 2\n", 0), 0u) << once;
  EXPECT_EQ(io::format_g2o(io::parse_g2o(once, "g.g2o")), once);
  // Marks after a blank first line: that line is not written, so the kept line comes first.
  const std::string later =
      io::format_g2o(io::parse_g2o("\n" + kBom + kBom + "SOME_TAG 1 2\n" + text, "g.g2o"));
  EXPECT_EQ(later, once);
  EXPECT_EQ(io::format_g2o(io::parse_g2o(later, "g.g2o")), later);
  // A line of marks alone is blank (the third fuzz crash), and a vertex after a mark is a vertex.
  const auto marks = io::parse_g2o("SOME_TAG 1 2\n" + kBom + kBom + "\n" + kBom + text, "g.g2o");
  EXPECT_EQ(marks.vertices.size(), 2u);
  EXPECT_EQ(io::format_g2o(marks), once);
  EXPECT_EQ(io::parse_trajectory(kBom + kBom + "0 0 0 0 0 0 0 1\n", "t.tum").poses.size(), 1u);
}

TEST(ByteOrderMark, PhaseLogTextAndFile) {
  const std::string text = "timestamp_s,phase\n0,0.1\n1,0.2\n";
  EXPECT_EQ(io::parse_phase_log(kBom + text, "p.csv").timestamp_s.size(), 2u);
  const auto path = test_support::scratch() / "bom.csv";
  std::ofstream(path) << kBom << text;
  EXPECT_EQ(io::read_phase_log(path.string()).timestamp_s.size(), 2u);
}

TEST(ByteOrderMark, VertexStampsTextAndFile) {
  const std::string text = "id,timestamp_s\n0,1\n1,2\n";
  EXPECT_EQ(io::parse_vertex_stamps(kBom + text, "s.txt", {0, 1}).size(), 2u);
  // Without a header the mark sits before the first number.
  EXPECT_EQ(io::parse_vertex_stamps(kBom + "0 1\n1 2\n", "s.txt", {0, 1}).at(0), 1.0);
  const auto path = test_support::scratch() / "bom.stamps";
  std::ofstream(path) << kBom << text;
  EXPECT_EQ(io::read_vertex_stamps(path.string(), {0, 1}).size(), 2u);
}

TEST(ByteOrderMark, PlyTextAndFile) {
  const std::string text = kPlyHeader + "0 0 0 1 2 3\n1 1 1 4 5 6\n";
  EXPECT_EQ(io::parse_ply_ascii(kBom + text, "m.ply").positions.size(), 2u);
  const auto path = test_support::scratch() / "bom.ply";
  std::ofstream(path) << kBom << text;
  EXPECT_EQ(io::read_ply_file(path.string()).positions.size(), 2u);
}

TEST(ByteOrderMark, TrustCsvFile) {
  TrustTable table;
  table.gait = "g";
  table.intervals = {{0.1, 0.4, 1.0}, {0.6, 0.9, 0.5}};
  const auto path = test_support::scratch() / "bom.trust.csv";
  std::ofstream(path) << kBom << io::format_trust(table, io::TrustFileFormat::csv);
  EXPECT_EQ(io::read_trust_file(path.string()), table);
}

TEST(ByteOrderMark, TrustTextInEveryFormat) {
  TrustTable table;
  table.gait = "g";
  table.intervals = {{0.1, 0.4, 1.0}, {0.6, 0.9, 0.5}};
  for (const auto format :
       {io::TrustFileFormat::json, io::TrustFileFormat::csv, io::TrustFileFormat::yaml}) {
    EXPECT_EQ(io::parse_trust(kBom + io::format_trust(table, format), "t"), table)
        << static_cast<int>(format);
  }
}

// ---- YAML trust tables: nesting bounded like JSON's ----

TEST(TrustYamlReader, DeepFlowNestingInAUserKeyIsAnErrorNamingTheLimit) {
  TrustTable table;
  table.gait = "g";
  table.intervals = {{0.1, 0.4, 1.0}};
  const std::string text = io::format_trust(table, io::TrustFileFormat::yaml) +
                           "\nx-deep: " + std::string(100000, '[') + std::string(100000, ']') +
                           "\n";
  const std::string m = strict_input_error_of([&] { io::parse_trust(text, "deep.yaml"); });
  EXPECT_NE(m.find("deep.yaml: line"), std::string::npos) << m;
  EXPECT_NE(m.find("nested at most"), std::string::npos) << m;
}

TEST(TrustYamlReader, DeepBlockNestingInAUserKeyIsAnErrorNamingTheLimit) {
  TrustTable table;
  table.gait = "g";
  table.intervals = {{0.1, 0.4, 1.0}};
  std::string deep = "x-deep:\n";
  for (int level = 1; level <= 300; ++level) {
    deep += std::string(static_cast<std::size_t>(2 * level), ' ') + "k:\n";
  }
  deep += std::string(602, ' ') + "k: 1\n";
  const std::string m = strict_input_error_of([&] {
    io::parse_trust(io::format_trust(table, io::TrustFileFormat::yaml) + "\n" + deep, "deep.yaml");
  });
  EXPECT_NE(m.find("deep.yaml: line"), std::string::npos) << m;
}
