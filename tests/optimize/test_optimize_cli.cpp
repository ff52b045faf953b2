// `gaittrust optimize` as a user runs it: every front row reproduced by `gaittrust trust` on its
// gait file, the starting gait in all.csv, the same bytes for the same seed, and bad input: exit
// 2 naming the option, nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/timing/servo_feasible_timing.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../support/help_options.hpp"
#include "../support/run_program.hpp"
#include "optimize_csv.hpp"

namespace {

namespace fs = std::filesystem;
using test_support::run;
using test_support::RunResult;
using test_support::scratch;
using test_support::slurp;

std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
  return test_support::read_optimize_csv(p);
}

const std::string kSearch =
    "optimize --preset sidewind --vary lateral.amplitude_rad=0.2:1.2 "
    "--vary temporal_freq_rad_s=1:7 --objectives trusted-share,blur --threshold-deg 15 "
    "--population 16 --generations 10";

TEST(OptimizeCli, EveryFrontRowReproducesWithTrust) {
  const fs::path dir = scratch() / "front";
  const RunResult r = run(kSearch + " --out '" + dir.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = read_csv(dir / "pareto.csv");
  ASSERT_GE(rows.size(), 2u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"lateral.amplitude_rad", "temporal_freq_rad_s",
                                               "trusted_share", "blur_px", "gait_file"}));
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const fs::path gait = dir / rows[i][4];
    ASSERT_TRUE(fs::exists(gait)) << gait;
    const RunResult t = run("trust --gait '" + gait.string() + "' --threshold-deg 15");
    ASSERT_EQ(t.code, 0) << t.err;
    const auto table = gaittrust::io::parse_trust(t.out, "trust");
    // The same number, to the last digit: the row is the trust table of its gait file.
    EXPECT_EQ(std::stod(rows[i][2]), table.trusted_fraction()) << rows[i][4];
  }
}

TEST(OptimizeCli, StartingGaitIsInAllCsvAndTheSameSeedGivesTheSameBytes) {
  const fs::path a = scratch() / "a", b = scratch() / "b", c = scratch() / "c";
  ASSERT_EQ(run(kSearch + " --seed 7 --out '" + a.string() + "'").code, 0);
  ASSERT_EQ(run(kSearch + " --seed 7 --out '" + b.string() + "'").code, 0);
  ASSERT_EQ(run(kSearch + " --seed 8 --out '" + c.string() + "'").code, 0);
  for (const char* name : {"pareto.csv", "all.csv", "summary.json"}) {
    EXPECT_EQ(slurp(a / name), slurp(b / name)) << name;
  }
  EXPECT_NE(slurp(a / "all.csv"), slurp(c / "all.csv"));
  const auto all = read_csv(a / "all.csv");
  ASSERT_EQ(all.size(), 1u + 16u * 11u);
  // sidewind's lateral amplitude and temporal frequency (2 pi rad/s), the first evaluation.
  EXPECT_EQ(std::stod(all[1][0]), 0.6);
  EXPECT_EQ(std::stod(all[1][1]), 6.283185307179586);
}

TEST(OptimizeCli, IntegerKeysAreSearchedAsIntegersInTheGivenColumnOrder) {
  const fs::path dir = scratch() / "integer";
  const RunResult r =
      run("optimize --preset slither --vary robot.joints=8:24 --vary lateral.amplitude_rad=0.1:1 "
          "--objectives trusted-share,max-window --threshold-deg 15 --population 16 "
          "--generations 5 --out '" +
          dir.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto all = read_csv(dir / "all.csv");
  ASSERT_EQ(all[0][0], "robot.joints");
  ASSERT_EQ(all[0][1], "lateral.amplitude_rad");
  std::set<double> joints;
  for (std::size_t i = 1; i < all.size(); ++i) {
    const double n = std::stod(all[i][0]);
    EXPECT_EQ(n, std::round(n)) << i;
    EXPECT_TRUE(n >= 8 && n <= 24) << n;
    joints.insert(n);
  }
  EXPECT_GE(joints.size(), 5u);  // the search moves the count, not only the start's 16
  const auto rows = read_csv(dir / "pareto.csv");
  ASSERT_GE(rows.size(), 2u);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const RunResult t =
        run("trust --gait '" + (dir / rows[i][4]).string() + "' --threshold-deg 15");
    ASSERT_EQ(t.code, 0) << t.err;
    EXPECT_EQ(std::stod(rows[i][2]), gaittrust::io::parse_trust(t.out, "trust").trusted_fraction());
    EXPECT_NE(slurp(dir / rows[i][4]).find("\"joints\": " + rows[i][0] + ","), std::string::npos)
        << slurp(dir / rows[i][4]);
  }
}

TEST(OptimizeCli, ARerunLeavesNoStaleRowFilesAndDrawsTheFront) {
  const fs::path dir = scratch() / "rerun";
  ASSERT_EQ(run(kSearch + " --out '" + dir.string() + "'").code, 0);
  const std::size_t first_rows = read_csv(dir / "pareto.csv").size() - 1;
  ASSERT_GE(first_rows, 2u);
  ASSERT_TRUE(fs::exists(dir / "pareto_001.gait.json"));
  std::ofstream(dir / "pareto_notes.txt") << "mine\n";
  // One objective: a front of one gait.
  ASSERT_EQ(run("optimize --preset sidewind --vary lateral.amplitude_rad=0.2:1.2 "
                "--objectives trusted-share --threshold-deg 15 --population 8 --generations 1 "
                "--out '" +
                dir.string() + "'")
                .code,
            0);
  ASSERT_EQ(read_csv(dir / "pareto.csv").size(), 2u);
  EXPECT_TRUE(fs::exists(dir / "pareto_000.gait.json"));
  for (std::size_t i = 1; i < first_rows; ++i) {
    EXPECT_FALSE(fs::exists(dir / ("pareto_00" + std::to_string(i) + ".gait.json"))) << i;
  }
  EXPECT_TRUE(fs::exists(dir / "pareto_notes.txt"));  // not a row file: left alone
  const std::string png = slurp(dir / "pareto.png");
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  // The IHDR's width and height (big-endian at bytes 16 and 20): 1000 x 700.
  const auto be32 = [&png](std::size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) |
           (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  EXPECT_EQ(be32(16), 1000u);
  EXPECT_EQ(be32(20), 700u);
}

// feasible-rate is the servo-feasible designer's highest average rate of the row's gait file, and
// at a constant rate (--max-phase-accel 0) it is W over the joints' peak speed per cycle, which
// the joint-speed column gives independently (4096 finite steps at the gait's own rate).
TEST(OptimizeCli, FeasibleRateRowsAreTheirGaitFilesHighestServoFeasibleRate) {
  const fs::path dir = scratch() / "feasible";
  const RunResult r =
      run("optimize --preset slither --vary lateral.amplitude_rad=0.1:0.9 "
          "--vary lateral.spatial_freq_rad=0.3:1.2 --objectives trusted-share,feasible-rate "
          "--constraint 'joint-speed<=100' --max-joint-speed 3 --max-phase-accel 0 "
          "--threshold-deg 15 --population 8 --generations 3 --out '" +
          dir.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = read_csv(dir / "pareto.csv");
  ASSERT_GE(rows.size(), 2u);
  ASSERT_EQ(rows[0][3], "feasible_rate_cycles_per_s");
  const auto all = read_csv(dir / "all.csv");
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(all[0].begin(), all[0].end(), name) - all[0].begin());
  };
  const std::size_t rate = column("feasible_rate_cycles_per_s"), peak = column("joint_speed_rad_s");
  ASSERT_LT(peak, all[0].size());
  for (std::size_t i = 1; i < all.size(); ++i) {
    const double cycles_per_s = 1.0;  // slither's own rate: the searched keys leave it
    const double per_cycle = std::stod(all[i][peak]) / cycles_per_s;
    EXPECT_NEAR(std::stod(all[i][rate]) * per_cycle, 3.0, 3e-3) << i;
  }
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto gait = gaittrust::io::read_gait_file((dir / rows[i].back()).string());
    EXPECT_EQ(std::stod(rows[i][3]), gaittrust::highest_servo_feasible_rate(gait, {3.0, 0.0}))
        << rows[i].back();
  }
  const std::string summary = slurp(dir / "summary.json");
  EXPECT_NE(summary.find("\"max_joint_speed_rad_s\": 3"), std::string::npos) << summary;
}

TEST(OptimizeCli, BadInputExitsTwoNamingTheOptionAndWritesNothing) {
  const std::string base = "optimize --preset sidewind --threshold-deg 15 ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--vary lateral.amplitud_rad=0:1 --objectives trusted-share", "--vary"},
      {"--vary lateral.amplitude_rad=0.8:0.8 --objectives trusted-share", "--vary"},
      {"--vary lateral.amplitude_rad=0.1:0.3 --objectives trusted-share", "--vary"},
      {"--vary lateral.amplitude_rad=0.2:1 --objectives trusted-share,speedy", "--objectives"},
      {"--vary lateral.amplitude_rad=0.2:1 --objectives trusted-share "
       "--constraint 'trusted-share>=0.6' --constraint 'trusted-share<=0.2'",
       "--constraint"},
      {"--vary lateral.amplitude_rad=0.2:1 --objectives trusted-share --population 10",
       "--population"},
      {"--vary robot.joints=8.5:20 --objectives trusted-share", "--vary"},
      {"--vary lateral.amplitude_rad=0.2:1 --objectives speed --physics-cycles 0",
       "--physics-cycles"},
      {"--vary lateral.amplitude_rad=0.2:1 --objectives speed --threads 0", "--threads"},
      {"--vary lateral.amplitude_rad=0.2:1 --objectives trusted-frames-per-m --blur-px 0",
       "--blur-px"},
      {"--vary lateral.amplitude_rad=0.2:1 --objectives speed "
       "--constraint 'speed>=0.5' --constraint 'speed<=0.1'",
       "--constraint"},
      {"--vary lateral.amplitude_rad=0.2:1 --objectives speed --constraint 'joint-speed<=-1'",
       "--constraint"},
      // The preset's robot has no joint speed limit: feasible-rate has nothing to bound it.
      {"--vary lateral.amplitude_rad=0.2:1 --objectives trusted-share,feasible-rate",
       "--max-joint-speed"},
      {"--vary lateral.amplitude_rad=0.2:1 --objectives feasible-rate --max-joint-speed -3",
       "--max-joint-speed"},
  };
  for (const auto& [args, option] : cases) {
    const fs::path dir = scratch() / "bad";
    const RunResult r = run(base + args + " --out '" + dir.string() + "'");
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_NE(r.err.find(option), std::string::npos) << args << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir)) << args;
  }
}

// --help lists the objectives, and docs/cli.md's optimize section names every option of it.
TEST(OptimizeCli, HelpListsTheObjectivesAndCliMdEveryOption) {
  const RunResult r = run("optimize --help");
  ASSERT_EQ(r.code, 0);
  for (const char* name : {"trusted-share", "max-window", "blur", "speed", "cost-of-transport",
                           "trusted-frames-per-m", "joint-speed"}) {
    EXPECT_NE(r.out.find(name), std::string::npos) << name;
  }
  const std::string section =
      test_support::cli_doc_section(GAITTRUST_SOURCE_DIR, "## `gaittrust optimize`");
  ASSERT_FALSE(section.empty());
  const std::vector<std::string> options = test_support::help_options(r.out);
  for (const std::string& option : options) {
    EXPECT_NE(section.find("`" + option), std::string::npos) << option;
  }
  EXPECT_GE(options.size(), 15u);
}

}  // namespace
