// `gaittrust optimize` with physics objectives as a user runs it (label physics: a few seconds of
// MuJoCo each): every front row reproduced by `locomote` on its gait file (and timing file), its
// trusted frames per metre from `trust`'s share and that distance, the front non-dominated, the
// same front for any --threads, and Ctrl+C writing a valid partial front.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gaittrust/io/trust_file.hpp>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../support/run_program.hpp"
#include "../support/shared_helpers.hpp"
#include "optimize_csv.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using test_support::quoted;
using test_support::run;
using test_support::RunResult;
using test_support::scratch;
using test_support::slurp;

using Rows = test_support::CsvRows;
using test_support::read_optimize_csv;

std::size_t column(const Rows& rows, const std::string& name) {
  for (std::size_t i = 0; i < rows.at(0).size(); ++i) {
    if (rows[0][i] == name) {
      return i;
    }
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

double locomote_distance(const std::string& args) {
  const fs::path out = scratch() / "locomote";
  fs::remove_all(out);
  const RunResult r = run("locomote " + args + " --out " + quoted(out));
  EXPECT_EQ(r.code, 0) << r.err;
  return nlohmann::json::parse(slurp(out / "report.json"))["distance_m_per_cycle"].get<double>();
}

const std::string kPhysicsSearch =
    "optimize --preset slither --vary lateral.amplitude_rad=0.1:1.0 "
    "--vary temporal_freq_rad_s=3:9 --objectives trusted-frames-per-m,speed "
    "--constraint 'joint-speed<=8' --threshold-deg 15 --physics-cycles 2 --population 8 "
    "--generations 1 --seed 3";

TEST(OptimizePhysicsCli, EveryRowReproducesWithLocomoteAndTrust) {
  const fs::path dir = scratch() / "physics_front";
  const RunResult r = run(kPhysicsSearch + " --threads 2 --out " + quoted(dir));
  ASSERT_EQ(r.code, 0) << r.err;
  const Rows rows = read_optimize_csv(dir / "pareto.csv");
  ASSERT_GE(rows.size(), 3u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"lateral.amplitude_rad", "temporal_freq_rad_s",
                                               "trusted_frames_per_m", "distance_m_per_cycle",
                                               "gait_file"}));
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const fs::path gait = dir / rows[i][4];
    // The same run: locomote with the same cycles and seed gives the row's distance exactly.
    const double distance = locomote_distance("--gait " + quoted(gait) + " --cycles 2 --seed 3");
    EXPECT_EQ(std::stod(rows[i][3]), distance) << rows[i][4];
    // Trusted seconds per cycle (share / rate) x 30 fps / distance per cycle.
    const RunResult t = run("trust --gait " + quoted(gait) + " --threshold-deg 15");
    ASSERT_EQ(t.code, 0) << t.err;
    const double share = gaittrust::io::parse_trust(t.out, "trust").trusted_fraction();
    const double rate = std::stod(rows[i][1]) / (2.0 * std::numbers::pi);
    EXPECT_NEAR(std::stod(rows[i][2]), share / rate * 30.0 / distance,
                1e-12 * std::stod(rows[i][2]));
  }
  // Non-dominated (both maximised), and the start (all.csv's first row) beats no row on both.
  for (std::size_t a = 1; a < rows.size(); ++a) {
    for (std::size_t b = 1; b < rows.size(); ++b) {
      const double fa = std::stod(rows[a][2]), sa = std::stod(rows[a][3]);
      const double fb = std::stod(rows[b][2]), sb = std::stod(rows[b][3]);
      EXPECT_FALSE(fb >= fa && sb >= sa && (fb > fa || sb > sa)) << a << " by " << b;
    }
  }
  const Rows all = read_optimize_csv(dir / "all.csv");
  ASSERT_EQ(all.size(), 1u + 16u);
  const std::size_t js = column(all, "joint_speed_rad_s"), ok = column(all, "feasible");
  for (std::size_t i = 1; i < all.size(); ++i) {
    EXPECT_EQ(all[i][ok] == "1", std::stod(all[i][js]) <= 8.0) << i;
  }
  const double start_f = std::stod(all[1][column(all, "trusted_frames_per_m")]);
  const double start_s = std::stod(all[1][column(all, "distance_m_per_cycle")]);
  bool covered = false;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    covered = covered || (std::stod(rows[i][2]) >= start_f && std::stod(rows[i][3]) >= start_s);
  }
  EXPECT_TRUE(covered) << "the starting gait is better than the front";
}

TEST(OptimizePhysicsCli, BlurLimitRowsRunTheirDesignedTiming) {
  const fs::path dir = scratch() / "physics_blur";
  const RunResult r = run(
      "optimize --preset slither --vary lateral.amplitude_rad=0.1:1.0 "
      "--objectives trusted-frames-per-m,speed --threshold-deg 15 --blur-px 4 --physics-cycles 1 "
      "--population 8 --generations 0 --out " +
      quoted(dir));
  ASSERT_EQ(r.code, 0) << r.err;
  const Rows rows = read_optimize_csv(dir / "pareto.csv");
  ASSERT_GE(rows.size(), 2u);
  ASSERT_EQ(rows[0].back(), "timing_file");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    ASSERT_FALSE(rows[i][4].empty());
    // timing --blur-px 4 at the gait's own rate writes the same table.
    const fs::path designed = scratch() / "designed.timing.json";
    const RunResult t =
        run("timing --gait " + quoted(dir / rows[i][3]) +
            " --threshold-deg 15 --blur-px 4 --cycles-per-s 1 --out " + quoted(designed));
    ASSERT_EQ(t.code, 0) << t.err;
    EXPECT_EQ(slurp(designed), slurp(dir / rows[i][4]));
    EXPECT_EQ(std::stod(rows[i][2]),
              locomote_distance("--gait " + quoted(dir / rows[i][3]) + " --timing " +
                                quoted(dir / rows[i][4]) + " --cycles 1 --seed 1"));
  }
}

TEST(OptimizePhysicsCli, AUrdfRobotsRowsReproduceWithLocomoteOnIt) {
  // lab_snake: 12 movable joints, inertials locomote replaces (and says so).
  const std::string urdf = quoted(fs::path(test_support::kTestData + "robots/lab_snake.urdf"));
  const fs::path start = scratch() / "sidewind12.gait.json";
  std::string gait = slurp(test_support::kGaitsDir + "sidewind.gait.json");
  const auto at = gait.find("\"joints\": 16");
  ASSERT_NE(at, std::string::npos);
  gait.replace(at, 12, "\"joints\": 12");
  std::ofstream(start) << gait;
  const fs::path dir = scratch() / "urdf_front";
  const RunResult r = run("optimize --gait " + quoted(start) + " --robot " + urdf +
                          " --vary lateral.amplitude_rad=0.3:0.9 --objectives trusted-share,speed "
                          "--threshold-deg 15 --physics-cycles 2 --population 8 --generations 0 "
                          "--out " +
                          quoted(dir));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("URDF inertia"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(the starting gait's physics run)"), std::string::npos) << r.err;
  const Rows rows = read_optimize_csv(dir / "pareto.csv");
  ASSERT_GE(rows.size(), 2u);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(std::stod(rows[i][2]), locomote_distance("--gait " + quoted(dir / rows[i][3]) +
                                                       " --robot " + urdf + " --cycles 2 --seed 1"))
        << rows[i][3];
  }
}

TEST(OptimizePhysicsCli, TheFrontDoesNotDependOnThreads) {
  const fs::path one = scratch() / "threads1", three = scratch() / "threads3";
  ASSERT_EQ(run(kPhysicsSearch + " --threads 1 --out " + quoted(one)).code, 0);
  ASSERT_EQ(run(kPhysicsSearch + " --threads 3 --out " + quoted(three)).code, 0);
  for (const char* name : {"pareto.csv", "all.csv", "pareto_000.gait.json"}) {
    EXPECT_EQ(slurp(one / name), slurp(three / name)) << name;
  }
  auto s1 = nlohmann::json::parse(slurp(one / "summary.json"));
  auto s3 = nlohmann::json::parse(slurp(three / "summary.json"));
  EXPECT_EQ(s1["physics"]["threads"], 1);
  EXPECT_EQ(s3["physics"]["threads"], 3);
  s3["physics"]["threads"] = 1;
  EXPECT_EQ(s1, s3);
}

TEST(OptimizePhysicsCli, CtrlCWritesThePartialFrontAndSaysSo) {
  const fs::path dir = scratch() / "interrupted", err = scratch() / "interrupted.err";
  const std::string program = GAITTRUST_CLI;
  std::vector<std::string> args = {program,           "optimize",
                                   "--preset",        "slither",
                                   "--vary",          "lateral.amplitude_rad=0.1:1.0",
                                   "--objectives",    "trusted-frames-per-m,speed",
                                   "--threshold-deg", "15",
                                   "--population",    "8",
                                   "--generations",   "100",
                                   "--threads",       "2",
                                   "--out",           dir.string()};
  std::vector<char*> argv;
  for (auto& a : args) {
    argv.push_back(a.data());
  }
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  // Wait for the first progress line (2 s in): the search is under way, a batch done.
  const auto begin = std::chrono::steady_clock::now();
  while (slurp(err).find("s left") == std::string::npos &&
         std::chrono::steady_clock::now() - begin < std::chrono::seconds(60)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_EQ(kill(pid, SIGINT), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << slurp(err);
  EXPECT_EQ(WEXITSTATUS(status), 0) << slurp(err);
  EXPECT_NE(slurp(err).find("interrupted: wrote the front"), std::string::npos) << slurp(err);
  const auto summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  EXPECT_EQ(summary["partial"], true);
  const int done = summary["evaluations"].get<int>();
  EXPECT_LT(done, summary["planned_evaluations"].get<int>());
  EXPECT_GE(done, 8);
  EXPECT_EQ(done % 8, 0);  // whole generations (the batch in hand is dropped)
  EXPECT_EQ(read_optimize_csv(dir / "all.csv").size(), 1u + done);
  const Rows rows = read_optimize_csv(dir / "pareto.csv");
  ASSERT_GE(rows.size(), 2u);
  EXPECT_EQ(summary["pareto_size"].get<std::size_t>(), rows.size() - 1);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), rows[0].size());
    EXPECT_TRUE(fs::exists(dir / rows[i].back())) << rows[i].back();
  }
}

}  // namespace
