// `gaittrust optimize` as a user runs it: every front row reproduced by `gaittrust trust` on its
// gait file, the starting gait in all.csv, the same bytes for the same seed, and bad input: exit
// 2 naming the option, nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <gaittrust/io/trust_file.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "../support/run_program.hpp"

namespace {

namespace fs = std::filesystem;
using test_support::run;
using test_support::RunResult;
using test_support::scratch;
using test_support::slurp;

std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(slurp(p));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream l(line);
    for (std::string cell; std::getline(l, cell, ',');) {
      cells.push_back(cell);
    }
    rows.push_back(cells);
  }
  return rows;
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
  for (const char* name : {"trusted-share", "max-window", "blur"}) {
    EXPECT_NE(r.out.find(name), std::string::npos) << name;
  }
  const std::string doc = slurp(fs::path(GAITTRUST_SOURCE_DIR) / "docs" / "cli.md");
  const auto at = doc.find("## `gaittrust optimize`");
  ASSERT_NE(at, std::string::npos);
  const std::string section = doc.substr(at, doc.find("\n## ", at + 1) - at);
  std::istringstream lines(r.out);
  int options = 0;
  for (std::string line; std::getline(lines, line);) {
    const auto dash = line.find("--");
    if (dash == std::string::npos || line.find_first_not_of(' ') != dash) {
      continue;
    }
    const std::string option = line.substr(dash, line.find_first_of(" ,=", dash) - dash);
    if (option != "--help") {
      ++options;
      EXPECT_NE(section.find("`" + option), std::string::npos) << option;
    }
  }
  EXPECT_GE(options, 15);
}

}  // namespace
