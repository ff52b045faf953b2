// The `gaittrust` program as a user runs it: outputs, exit codes, one-line errors, untouched files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/model/curve.hpp>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/trust/trust.hpp>
#include <gaittrust/version.hpp>
#include <iterator>
#include <nlohmann/json.hpp>
#include <numeric>
#include <random>
#include <sstream>

#include "../support/run_program.hpp"
#include "reference_model.hpp"
#include "test_support.hpp"

using namespace gaittrust;
namespace fs = std::filesystem;

namespace {

using Result = test_support::RunResult;
using test_support::run;
using test_support::scratch;
using test_support::slurp;

std::string write_gait(const Gait& g, const std::string& name) {
  const auto path = (scratch() / name).string();
  io::write_gait_file(path, g);
  return path;
}

std::vector<std::vector<double>> parse_csv(const std::string& text, std::string* header) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, *header);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

TEST(Cli, PresetsListsNameTabDescription) {
  const Result r = run("presets");
  ASSERT_EQ(r.code, 0) << r.err;
  std::istringstream in(r.out);
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    EXPECT_NE(line.find('\t'), std::string::npos);
    EXPECT_EQ(line.substr(0, line.find('\t')), presets()[n].name);
    ++n;
  }
  EXPECT_EQ(n, presets().size());
}

TEST(Cli, PresetWritesTheGaitFile) {
  const Result r = run("preset slither");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(io::parse_gait(r.out, "stdout"), *find_preset("slither"));
}

TEST(Cli, CurveAgreesWithIndependentImplementation) {
  // Any valid gait file: deviation to 0.01 deg, angular speed to 0.5 % of its peak (the accuracy
  // the docs promise).
  std::mt19937 rng(53);
  for (int trial = 0; trial < 6; ++trial) {
    Gait g = test_support::random_gait(rng, 4 + 6 * trial);
    g.temporal_freq_rad_s = 1.0 + trial;
    const std::string path = write_gait(g, "curve" + std::to_string(trial) + ".gait.json");
    const int s = 250 + 50 * trial;
    const Result r = run("curve --gait '" + path + "' --samples " + std::to_string(s));
    ASSERT_EQ(r.code, 0) << r.err;
    std::string header;
    const auto rows = parse_csv(r.out, &header);
    EXPECT_EQ(header, "phase,deviation_deg,angular_speed_deg_s");
    ASSERT_EQ(rows.size(), static_cast<std::size_t>(s));
    const auto ref = reference::curve(g, s);
    const double to_deg_s = g.temporal_freq_rad_s / (2 * std::numbers::pi) * 180 / std::numbers::pi;
    double peak = 0;
    for (double v : ref.speed_rad_cycle) peak = std::max(peak, v * to_deg_s);
    for (int i = 0; i < s; ++i) {
      EXPECT_DOUBLE_EQ(rows[i][0], static_cast<double>(i) / s);
      EXPECT_NEAR(rows[i][1], ref.deviation_deg[i], 0.01) << i;
      EXPECT_NEAR(rows[i][2], ref.speed_rad_cycle[i] * to_deg_s, 0.005 * peak) << i;
    }
  }
}

TEST(Cli, TrustMatchesLibraryInEveryFormat) {
  const Gait g = *find_preset("sidewind");
  const std::string path = write_gait(g, "sw.gait.json");
  TrustRule rule;
  rule.threshold_deg = 14.36;
  const TrustTable table = make_trust_table(compute_curve(g, 1000), rule, "sidewind");
  for (const char* f : {"json", "csv", "yaml", "cpp"}) {
    const Result r = run("trust --gait '" + path + "' --threshold-deg 14.36 --format " + f);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out, io::format_trust(table, io::parse_table_file_format(f, "f"))) << f;
  }
  // Format from the --out extension.
  const auto out = (scratch() / "t.trust.yaml").string();
  ASSERT_EQ(run("trust --gait '" + path + "' --threshold-deg 14.36 --out '" + out + "'").code, 0);
  EXPECT_EQ(io::read_trust_file(out), table);
}

TEST(Cli, SweepIsRowMajorWithFirstAxisSlowest) {
  const Gait g = *find_preset("sidewind");
  const std::string path = write_gait(g, "sweep.gait.json");
  const Result r = run("sweep --gait '" + path +
                       "' --vary lateral.amplitude_rad=0.4:0.6:3 --vary robot.joints=8:10:2 "
                       "--threshold-deg 20 --samples 200 --threads 2");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << "no progress bar when stderr is not a terminal: " << r.err;
  std::string header;
  const auto rows = parse_csv(r.out, &header);
  EXPECT_EQ(
      header,
      "lateral.amplitude_rad,robot.joints,max_deviation_deg,min_deviation_deg,trusted_fraction");
  ASSERT_EQ(rows.size(), 6u);
  const double amps[] = {0.4, 0.5, 0.6};
  const int joints[] = {8, 10};
  for (int i = 0; i < 6; ++i) {
    Gait v = g;
    v.lateral.amplitude_rad = amps[i / 2];
    v.robot.joints = joints[i % 2];
    EXPECT_DOUBLE_EQ(rows[i][0], amps[i / 2]);
    EXPECT_DOUBLE_EQ(rows[i][1], joints[i % 2]);
    const auto c = compute_curve(v, 200);
    EXPECT_DOUBLE_EQ(rows[i][2], c.max_deviation_deg());
    EXPECT_DOUBLE_EQ(rows[i][3], c.min_deviation_deg());
    int trusted = 0;
    for (double d : c.deviation_deg) trusted += d <= 20;
    EXPECT_DOUBLE_EQ(rows[i][4], trusted / 200.0);
  }
}

// The subcommand names a help text lists under "Subcommands:", read from the program itself so
// that a new subcommand is covered without editing this test.
std::vector<std::string> listed_subcommands(const std::string& help) {
  std::vector<std::string> names;
  std::istringstream in(help);
  std::string line;
  bool listing = false;
  while (std::getline(in, line)) {
    if (line.rfind("Subcommands:", 0) == 0) {
      listing = true;
    } else if (listing && line.rfind("  ", 0) == 0 && line.size() > 2 && line[2] != ' ') {
      names.push_back(line.substr(2, line.find(' ', 2) - 2));
    } else if (listing && !line.empty() && line[0] != ' ') {
      listing = false;
    }
  }
  return names;
}

// The "Usage:" line of a help text.
std::string usage_line(const std::string& help) {
  const auto at = help.find("Usage:");
  return at == std::string::npos ? "" : help.substr(at, help.find('\n', at) - at);
}

TEST(Cli, HelpOnEverySubcommand) {
  const Result top = run("--help");
  ASSERT_EQ(top.code, 0) << top.err;
  EXPECT_NE(usage_line(top.out).find(GAITTRUST_CLI), std::string::npos) << top.out;
  // Every subcommand, nested ones too (graph info), breadth first from the top-level list.
  std::vector<std::string> paths = listed_subcommands(top.out);
  ASSERT_GE(paths.size(), 12u) << top.out;
  for (const std::string name : {"presets", "sweep", "graph", "replay", "simulate"}) {
    EXPECT_NE(std::find(paths.begin(), paths.end(), name), paths.end()) << name << top.out;
  }
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const std::string path = paths[i];
    if (!GAITTRUST_HAVE_SIMULATOR && path == "simulate") {
      continue;  // built without the simulator (the sanitizer stage of CI)
    }
    const Result r = run(path + " --help");
    EXPECT_EQ(r.code, 0) << path << r.err;
    // The usage names the subcommand: "gaittrust graph info" (or gaittrust-simulate, which
    // `gaittrust simulate` runs).
    const std::string name =
        path.substr(path.rfind(' ') == std::string::npos ? 0 : path.rfind(' ') + 1);
    const std::string usage = usage_line(r.out);
    const bool named = usage.find(" " + path + " ") != std::string::npos ||
                       usage.find("-" + name + " ") != std::string::npos;
    EXPECT_TRUE(named) << path << ": " << usage;
    for (const auto& sub : listed_subcommands(r.out)) {
      paths.push_back(path + " " + sub);
    }
  }
}

TEST(Cli, UnknownSubcommandIsNamedWithTheRealOnes) {
  const Result r = run("frobnicate");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;  // one line
  EXPECT_NE(r.err.find("'frobnicate'"), std::string::npos) << r.err;
  for (const std::string name : {"curve", "trust", "replay", "sweep", "simulate"}) {
    EXPECT_NE(r.err.find(name), std::string::npos) << name << ": " << r.err;
  }
  // Nested: graph names its own subcommands.
  const Result nested = run("graph frobnicate");
  EXPECT_EQ(nested.code, 2);
  EXPECT_NE(nested.err.find("'frobnicate'"), std::string::npos) << nested.err;
  EXPECT_NE(nested.err.find("convert"), std::string::npos) << nested.err;
  // No subcommand at all still says one is required; known ones still run.
  EXPECT_NE(run("").err.find("subcommand is required"), std::string::npos);
  EXPECT_EQ(run("presets").code, 0);
}

TEST(Cli, VersionIsTheProjectVersion) {
  const Result r = run("--version");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, std::string("gaittrust ") + GAITTRUST_PROJECT_VERSION + "\n");
  EXPECT_STREQ(gaittrust::kVersion, GAITTRUST_PROJECT_VERSION);
}

TEST(Cli, SummaryShowsTheDefaultGait) {
  const Result r = run("summary");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("max 102.24 deg"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("minimum at phase 0.3453"), std::string::npos) << r.out;
}

class BadArguments : public ::testing::TestWithParam<std::string> {};

TEST_P(BadArguments, ExitTwoWithOneLine) {
  static const std::string good = [] {
    return write_gait(*find_preset("sidewind"), "good.gait.json");
  }();
  static const std::string bad = [] {
    const auto p = (scratch() / "bad.gait.json").string();
    std::ofstream(p)
        << R"({"format": "gaittrust.gait/1", "robot": {"joints": 16}, "lateral": {}, "dorsal": {"amplitude_rad": "x"}})";
    return p;
  }();
  std::string args = GetParam();
  for (auto [from, to] : {std::pair<std::string, std::string>{"GOOD", good},
                          {"BAD", bad},
                          {"DATA", GAITTRUST_SOURCE_DIR "/tests/data"}}) {
    for (auto pos = args.find(from); pos != std::string::npos; pos = args.find(from))
      args.replace(pos, from.size(), to);
  }
  const Result r = run(args);
  EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
  EXPECT_EQ(r.err.rfind("gaittrust: ", 0), 0u) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadArguments,
    ::testing::Values(
        "", "frobnicate", "preset", "preset nosuchgait", "curve", "curve --gait",
        "curve --gait /nonexistent.gait.json", "curve --gait BAD",
        "curve --gait GOOD --samples abc", "curve --gait GOOD --samples 0",
        "curve --gait GOOD --samples 2000000", "curve --gait GOOD --bogus", "trust --gait GOOD",
        "trust --gait GOOD --threshold-deg 5 --window 0.01",
        "trust --gait GOOD --threshold-deg 500", "trust --gait GOOD --threshold-deg nan",
        "trust --gait GOOD --window 0", "trust --gait GOOD --smooth 10",
        "trust --gait GOOD --smooth 10 5", "trust --gait GOOD --threshold-deg 5 --format xml",
        "trust --gait GOOD --threshold-deg 5 --max-speed-deg-s -3",
        "trust --gait GOOD --threshold-deg 5 --out /nonexistent_dir/t.json",
        "sweep --gait GOOD --threshold-deg 5",
        "sweep --gait GOOD --vary lateral.amplitude_rad --threshold-deg 5",
        "sweep --gait GOOD --vary nosuch.key=0:1:3 --threshold-deg 5",
        "sweep --gait GOOD --vary lateral.amplitude_rad=0:1:0 --threshold-deg 5",
        "sweep --gait GOOD --vary lateral.amplitude_rad=0:x:3 --threshold-deg 5",
        "sweep --gait GOOD --vary robot.joints=2:3:3 --threshold-deg 5",
        "sweep --gait GOOD --vary robot.joints=1:3:3 --threshold-deg 5",
        "sweep --gait GOOD --vary lateral.amplitude_rad=0:1:3 --threshold-deg 5 --threads -1",
        "sweep --gait GOOD --vary lateral.amplitude_rad=0:1:100000 --vary "
        "dorsal.amplitude_rad=0:1:100000 --threshold-deg 5",
        "sweep --gait GOOD --vary lateral.amplitude_rad=0:1:3 --vary lateral.amplitude_rad=0:1:2 "
        "--threshold-deg 5",
        "summary --preset nosuch",
        "ate --estimate DATA/freiburg1_xyz-rgbdslam.txt --groundtruth DATA/KITTI_00_gt.txt",
        "ate --estimate DATA/freiburg1_xyz-rgbdslam.txt --groundtruth "
        "DATA/freiburg1_xyz-groundtruth.txt --align se2",
        "ate --estimate DATA/freiburg1_xyz-rgbdslam.txt --groundtruth "
        "DATA/freiburg1_xyz-groundtruth.txt --max-dt 1e-8",
        "ate --estimate GOOD --groundtruth DATA/freiburg1_xyz-groundtruth.txt",
        "rpe --estimate DATA/freiburg1_xyz-ORB_kf_mono.txt --groundtruth "
        "DATA/freiburg1_xyz-groundtruth.txt --delta 32"));

TEST(Cli, AtePrintsTheSpecKeys) {
  const std::string d = GAITTRUST_SOURCE_DIR "/tests/data/";
  const Result r = run("ate --estimate " + d + "freiburg1_xyz-rgbdslam.txt --groundtruth " + d +
                       "freiburg1_xyz-groundtruth.txt --align sim3");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("{\"pairs\":786,\"rmse_m\":0.0133940", 0), 0u) << r.out;
  for (const char* key : {"\"mean_m\"", "\"median_m\"", "\"max_m\"", "\"scale\":1.00792"}) {
    EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
  }
  const Result p =
      run("rpe --estimate " + d + "KITTI_00_ORB.txt --groundtruth " + d + "KITTI_00_gt.txt");
  ASSERT_EQ(p.code, 0) << p.err;
  EXPECT_EQ(p.out.rfind("{\"pairs\":4540,\"trans_rmse_m\":0.02812", 0), 0u) << p.out;
}

TEST(Cli, FailedCommandLeavesExistingOutputUntouched) {
  const auto out = scratch() / "keep.json";
  std::ofstream(out) << "precious";
  const std::string good = write_gait(*find_preset("sidewind"), "keep.gait.json");
  EXPECT_EQ(
      run("trust --gait /nonexistent.gait.json --threshold-deg 5 --out '" + out.string() + "'")
          .code,
      2);
  EXPECT_EQ(
      run("trust --gait '" + good + "' --threshold-deg 500 --out '" + out.string() + "'").code, 2);
  EXPECT_EQ(run("curve --gait '" + good + "' --samples 1 --out '" + out.string() + "'").code, 2);
  EXPECT_EQ(slurp(out), "precious");
  for (const auto& e : fs::directory_iterator(scratch())) {
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
  }
}

TEST(Cli, ReplayDropsUntrustedPosesAndReports) {
  // Constructed by hand: 10 poses at t = 0 .. 0.9 s, one gait cycle per second, t0 = -0.05, so pose
  // i has phase 0.05 + i / 10; the table trusts [0.2, 0.5): poses 2, 3, 4 stay.
  const auto traj = scratch() / "ten.tum";
  {
    std::ofstream out(traj);
    for (int i = 0; i < 10; ++i) out << i / 10.0 << " " << i << " 0 0 0 0 0 1\n";
  }
  TrustTable table;
  table.gait = "sidewind";
  table.intervals = {{0.2, 0.5, 1.0}};
  const auto trust = (scratch() / "t.trust.json").string();
  io::write_trust_file(trust, table, io::TrustFileFormat::json);
  Gait g = *find_preset("sidewind");
  g.temporal_freq_rad_s = 2 * std::numbers::pi;
  const std::string gait = write_gait(g, "replay.gait.json");
  const auto kept = scratch() / "kept.tum";
  const Result r =
      run("replay --trajectory '" + traj.string() + "' --gait '" + gait + "' --t0 -0.05 --trust '" +
          trust + "' --filtered-out '" + kept.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("\"after\": {\n    \"vertices\": 3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"dropped\": 7"), std::string::npos) << r.out;
  EXPECT_EQ(slurp(kept),
            "# timestamp tx ty tz qx qy qz qw\n0.2 2 0 0 0 0 0 1\n0.3 3 0 0 0 0 0 1\n0.4 4 0 0 0 0 "
            "0 1\n");
}

TEST(Cli, ReplayBridgesAGraphByHand) {
  // A 2D chain of 10 unit steps along x, vertex i at time i / 10 s (stamps file), one gait cycle
  // per second, t0 = -0.05: vertex i has phase 0.05 + i / 10. Trusted [0, 0.2) with G = 1 and
  // [0.5, 0.7) with G = 0.5: kept 0, 1 and 5, 6; the bridge 1 -> 5 is four steps, (4, 0, 0), with
  // information scaled by 0.5; the loop 0 -> 9 is dropped.
  const auto graph = scratch() / "chain.g2o", stamps = scratch() / "chain.stamps";
  {
    std::ofstream g(graph), s(stamps);
    s << "id,timestamp_s\n";
    for (int i = 0; i < 10; ++i) {
      g << "VERTEX_SE2 " << i << " " << i << " 0 0\n";
      s << i << "," << i / 10.0 << "\n";
    }
    g << "FIX 0\n# a comment\nPARAMS_X 1 2\n";
    for (int i = 0; i < 9; ++i)
      g << "EDGE_SE2 " << i << " " << i + 1 << " 1 0 0 100 0 0 100 0 400\n";
    g << "EDGE_SE2 0 9 9 0 0 1 0 0 1 0 1\n";
  }
  TrustTable table;
  table.gait = "sidewind";
  table.intervals = {{0.0, 0.2, 1.0}, {0.5, 0.7, 0.5}};
  const auto trust = (scratch() / "g.trust.json").string();
  io::write_trust_file(trust, table, io::TrustFileFormat::json);
  Gait g = *find_preset("sidewind");
  g.temporal_freq_rad_s = 2 * std::numbers::pi;
  const std::string gait = write_gait(g, "replay_graph.gait.json");
  const auto kept = scratch() / "kept.g2o";
  const Result r = run("replay --trajectory '" + graph.string() + "' --stamps '" + stamps.string() +
                       "' --gait '" + gait + "' --t0 -0.05 --trust '" + trust +
                       "' --filtered-out '" + kept.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto report = nlohmann::json::parse(r.out);
  EXPECT_EQ(report["input"], "g2o");
  EXPECT_EQ(report["before"]["vertices"], 10);
  EXPECT_EQ(report["before"]["edges"], 10);
  EXPECT_EQ(report["after"]["vertices"], 4);
  EXPECT_EQ(report["after"]["edges"], 3);  // 0-1, the bridge 1-5, 5-6
  EXPECT_EQ(report["dropped"], 6);
  EXPECT_EQ(report["edges"]["bridged"], 1);
  EXPECT_EQ(report["edges"]["dropped"], 8);
  EXPECT_EQ(report["edges"]["scaled"], 2);
  // Four steps of information diag(100, 100, 400): var(x) = 4 / 100, var(th) = 4 / 400,
  // var(y) = 4 / 100 + (3^2 + 2^2 + 1^2) / 400 = 0.075; cov(y, th) = (3 + 2 + 1) / 400 = 0.015.
  // Information = 0.5 * inverse(covariance): xx 12.5; [yy y-th; th-th] = 0.5 / det * [...].
  const double vy = 0.075, vt = 0.01, cyt = 0.015, det = vy * vt - cyt * cyt;
  const std::string text = slurp(kept);
  const auto at = text.find("EDGE_SE2 1 5 ");
  ASSERT_NE(at, std::string::npos);
  std::istringstream fields(text.substr(at + 13, text.find('\n', at) - at - 13));
  std::vector<double> v((std::istream_iterator<double>(fields)), std::istream_iterator<double>());
  ASSERT_EQ(v.size(), 9u);
  EXPECT_NEAR(v[0], 4.0, 1e-12);
  EXPECT_NEAR(v[1], 0.0, 1e-12);
  EXPECT_NEAR(v[2], 0.0, 1e-12);
  EXPECT_NEAR(v[3], 0.5 / 0.04, 1e-9);
  EXPECT_NEAR(v[4], 0.0, 1e-9);
  EXPECT_NEAR(v[5], 0.0, 1e-9);
  EXPECT_NEAR(v[6], 0.5 * vt / det, 1e-9);
  EXPECT_NEAR(v[7], -0.5 * cyt / det, 1e-9);
  EXPECT_NEAR(v[8], 0.5 * vy / det, 1e-9);
  EXPECT_NE(text.find("FIX 0\n# a comment\nPARAMS_X 1 2\n"), std::string::npos) << text;
  EXPECT_NE(text.find("EDGE_SE2 5 6 1 0 0 50 0 0 50 0 200\n"), std::string::npos) << text;
}

TEST(Cli, CurveFlagSpikesAddsAColumnAndTheDefaultIsUnchanged) {
  const std::string d = GAITTRUST_SOURCE_DIR "/tests/data/";
  const std::string gait = d + "sidewind_lateral_slope_0.2.gait.json";
  // The default CSV: what `curve` wrote before the option existed (a Release build's output):
  // the same header, rows and phases, the numbers to 1e-9 relative, since another build (the
  // sanitizers' -O1) rounds their last digits differently (the byte-for-byte comparison failed
  // there). Within one build, the flagged output's first columns are the plain output's bytes.
  const Result plain = run("curve --gait '" + gait + "' --samples 200");
  ASSERT_EQ(plain.code, 0) << plain.err;
  {
    std::istringstream got(plain.out), want(slurp(d + "sidewind_lateral_slope_0.2.curve_200.csv"));
    std::string g, w;
    std::getline(got, g);
    std::getline(want, w);
    EXPECT_EQ(g, w);
    int rows = 0;
    for (; std::getline(want, w); ++rows) {
      ASSERT_TRUE(std::getline(got, g)) << rows;
      std::vector<std::string> gf, wf;
      std::istringstream gs(g), ws(w);
      for (std::string f; std::getline(gs, f, ',');) gf.push_back(f);
      for (std::string f; std::getline(ws, f, ',');) wf.push_back(f);
      ASSERT_EQ(gf.size(), 3u) << g;
      ASSERT_EQ(wf.size(), 3u) << w;
      EXPECT_EQ(gf[0], wf[0]) << rows;
      for (int k = 1; k < 3; ++k) {
        const double a = std::stod(gf[k]), b = std::stod(wf[k]);
        EXPECT_NEAR(a, b, 1e-9 * std::max(1.0, std::abs(b))) << rows << ": " << g << " / " << w;
      }
    }
    EXPECT_EQ(rows, 200);
    EXPECT_FALSE(std::getline(got, g)) << g;
  }
  const Result flagged = run("curve --gait '" + gait + "' --samples 200 --flag-spikes");
  ASSERT_EQ(flagged.code, 0) << flagged.err;
  std::istringstream a(plain.out), b(flagged.out);
  std::string la, lb;
  std::getline(a, la);
  std::getline(b, lb);
  EXPECT_EQ(lb, la + ",speed_spike");
  std::vector<int> spikes;
  for (int i = 0; std::getline(a, la); ++i) {
    ASSERT_TRUE(std::getline(b, lb)) << i;
    // The same three columns, then 0 or 1.
    ASSERT_EQ(lb.substr(0, la.size()), la) << i;
    const std::string flag = lb.substr(la.size());
    ASSERT_TRUE(flag == ",0" || flag == ",1") << i << ": " << lb;
    if (flag == ",1") spikes.push_back(i);
  }
  EXPECT_FALSE(std::getline(b, lb));
  // The long axis flips over the steps 99 -> 100 and 199 -> 0 (half-turn steps, conventions.md 17).
  EXPECT_EQ(spikes, (std::vector<int>{99, 199}));
  // Only for a model curve.
  const Result recorded = run("curve --recording x.tum --phase-log p.csv --flag-spikes");
  EXPECT_EQ(recorded.code, 2);
  EXPECT_NE(recorded.err.find("--flag-spikes"), std::string::npos) << recorded.err;
}

namespace {

// A TUM file of positions (x, 0, 0) at t = 0.1 k, identity orientation, for the rows k given.
std::string ate_common_tum(const std::string& name, const std::vector<int>& rows,
                           const std::function<double(int)>& x) {
  const auto path = (scratch() / name).string();
  std::ofstream f(path);
  for (int k : rows) {
    f << 0.1 * k << " " << x(k) << " 0 0 0 0 0 1\n";
  }
  return path;
}

}  // namespace

TEST(Cli, AteCommonWithMeasuresOnlyTheFramesBothRunsTracked) {
  std::vector<int> all(10), first(7);
  std::iota(all.begin(), all.end(), 0);
  std::iota(first.begin(), first.end(), 0);
  const auto gt = ate_common_tum("common_gt.tum", all, [](int k) { return 0.05 * k; });
  // Run A is exact on frames 0..6 and 0.3 m off on 7..9; run B tracked only 0..6.
  const auto a =
      ate_common_tum("common_a.tum", all, [](int k) { return 0.05 * k + (k >= 7 ? 0.3 : 0.0); });
  const auto b = ate_common_tum("common_b.tum", first, [](int k) { return 0.05 * k + 0.01; });
  const Result whole = run("ate --estimate " + a + " --groundtruth " + gt + " --align none");
  ASSERT_EQ(whole.code, 0) << whole.err;
  const nlohmann::json w = nlohmann::json::parse(whole.out);
  EXPECT_EQ(w["pairs"], 10);
  EXPECT_NEAR(w["rmse_m"].get<double>(), 0.3 * std::sqrt(0.3), 1e-9);
  const Result common =
      run("ate --estimate " + a + " --groundtruth " + gt + " --align none --common-with " + b);
  ASSERT_EQ(common.code, 0) << common.err;
  const nlohmann::json c = nlohmann::json::parse(common.out);
  EXPECT_EQ(c["pairs"], 7);
  EXPECT_NEAR(c["rmse_m"].get<double>(), 0.0, 1e-12);
  // B against A's frames: all of B's own (A tracked every frame), its 1 cm offset.
  const Result reverse =
      run("ate --estimate " + b + " --groundtruth " + gt + " --align none --common-with " + a);
  ASSERT_EQ(reverse.code, 0) << reverse.err;
  EXPECT_EQ(nlohmann::json::parse(reverse.out)["pairs"], 7);
  EXPECT_NEAR(nlohmann::json::parse(reverse.out)["rmse_m"].get<double>(), 0.01, 1e-9);
  // Too few common frames for an alignment, a KITTI file and a missing one: exit 2, said why.
  const auto two = ate_common_tum("common_two.tum", {0, 1}, [](int k) { return 0.05 * k; });
  const Result few = run("ate --estimate " + a + " --groundtruth " + gt + " --common-with " + two);
  EXPECT_EQ(few.code, 2);
  const std::string d = GAITTRUST_SOURCE_DIR "/tests/data/";
  const Result kitti = run("ate --estimate " + a + " --groundtruth " + gt + " --common-with " + d +
                           "KITTI_00_gt.txt");
  EXPECT_EQ(kitti.code, 2);
  EXPECT_NE(kitti.err.find("--common-with"), std::string::npos) << kitti.err;
  EXPECT_EQ(
      run("ate --estimate " + a + " --groundtruth " + gt + " --common-with /nonexistent.tum").code,
      2);
}
