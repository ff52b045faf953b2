// The commands with two outputs (`replay --filtered-out F --report R`, `graph optimize --out G
// --report R`) as a user runs them with bad numbers and bad outputs: every number checked where it
// is read, every output path checked before any work, all outputs written together, and no file
// written that gaittrust's own readers refuse.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/io/replay_inputs.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/model/presets.hpp>
#include <numbers>

#include "../support/input_error_message.hpp"
#include "../support/run_program.hpp"
#include "../support/shared_helpers.hpp"

using namespace gaittrust;
namespace fs = std::filesystem;
using test_support::fresh_dir;
using test_support::run;
using test_support::slurp;

using test_support::quoted;

namespace {

// Ten poses at t = 0 .. 0.9 s, a gait of one cycle per second and a table trusting [0.2, 0.5):
// with --t0 -0.05 poses 2, 3 and 4 are kept. Returns the arguments up to --t0 (without it), with
// `trajectory` instead of the ten poses if given.
std::string replay_args(const fs::path& dir, const std::vector<TrustInterval>& trusted,
                        const fs::path& trajectory = {}) {
  {
    std::ofstream out(dir / "ten.tum");
    for (int i = 0; i < 10; ++i) out << i / 10.0 << " " << i << " 0 0 0 0 0 1\n";
  }
  TrustTable table;
  table.gait = "sidewind";
  table.intervals = trusted;
  io::write_trust_file((dir / "t.trust.json").string(), table, io::TrustFileFormat::json);
  Gait g = *find_preset("sidewind");
  g.temporal_freq_rad_s = 2 * std::numbers::pi;
  io::write_gait_file((dir / "g.gait.json").string(), g);
  const fs::path input = trajectory.empty() ? dir / "ten.tum" : trajectory;
  return "replay --trajectory '" + input.string() + "' --trust '" +
         (dir / "t.trust.json").string() + "' --gait '" + (dir / "g.gait.json").string() + "'";
}

}  // namespace

TEST(ReplayOutputs, TimeOfPhaseZeroMustBeFiniteAndInRange) {
  const auto dir = fresh_dir("replay_t0");
  const std::string args = replay_args(dir, {{0.2, 0.5, 1.0}});
  for (const std::string bad : {"nan", "inf", "-inf", "1e400", "1e300", "-2e12"}) {
    const auto r = run(args + " --t0 " + bad);
    EXPECT_EQ(r.code, 2) << bad << ": " << r.out;
    EXPECT_EQ(r.err.rfind("gaittrust: --t0: expected a number in [", 0), 0u) << bad << r.err;
    EXPECT_EQ(r.out, "") << bad;
  }
  EXPECT_EQ(run(args + " --t0 -1e12").code, 0);
  const auto r = run(args + " --t0 -0.05");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("\"dropped\": 7"), std::string::npos) << r.out;
  // The workbench reads t0 through the same loader: a NaN is refused there too.
  ReplayPaths p;
  p.input = (dir / "ten.tum").string();
  p.phase_source = ReplayPhaseSource::gait;
  p.t0_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(test_support::input_error_of([&] { load_replay_inputs(p); }),
            "t0: expected the time of phase 0 within -1e12 .. 1e12 s, got nan");
}

TEST(ReplayOutputs, BadReportPathLeavesTheFilteredOutputAsItWas) {
  const auto dir = fresh_dir("replay_bad_report");
  const std::string args = replay_args(dir, {{0.2, 0.5, 1.0}}) + " --t0 -0.05";
  const auto kept = dir / "kept.tum";
  std::ofstream(kept) << "old contents\n";
  // A missing folder, a folder, the same file under another name: refused before any work.
  for (const fs::path& report : {dir / "nodir" / "r.json", dir, dir / "." / "kept.tum"}) {
    const auto r = run(args + " --filtered-out " + quoted(kept) + " --report " + quoted(report));
    EXPECT_EQ(r.code, 2) << report;
    EXPECT_NE(r.err.find(report.string()), std::string::npos) << r.err;
    EXPECT_EQ(slurp(kept), "old contents\n") << report;
  }
  // The same holds the other way round: a bad --filtered-out leaves the report.
  const auto report = dir / "r.json";
  std::ofstream(report) << "old report\n";
  auto r = run(args + " --filtered-out " + quoted(dir / "nodir" / "k.tum") + " --report " +
               quoted(report));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(slurp(report), "old report\n");
  // A write that fails midway (the second output staged) leaves both, and no temporary.
  r = test_support::run_program("env", "GAITTRUST_FAIL_OUTPUT_AFTER=1 '" GAITTRUST_CLI "' " + args +
                                           " --filtered-out " + quoted(kept) + " --report " +
                                           quoted(report));
  EXPECT_NE(r.err.find("injected failure"), std::string::npos) << r.err;
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(slurp(kept), "old contents\n");
  EXPECT_EQ(slurp(report), "old report\n");
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
  }
  // And with good paths both are written.
  r = run(args + " --filtered-out " + quoted(kept) + " --report " + quoted(report));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(kept).substr(0, 6), "# time");
  EXPECT_NE(slurp(report).find("\"dropped\": 7"), std::string::npos);
}

TEST(ReplayOutputs, NothingKeptIsRefusedRatherThanAFileOurReadersReject) {
  // A header-only TUM file or a g2o file without vertices is one `gaittrust` cannot read back.
  const auto dir = fresh_dir("replay_nothing_kept");
  const std::string args = replay_args(dir, {}) + " --t0 0";
  const auto kept = dir / "kept.tum", report = dir / "r.json";
  auto r = run(args + " --filtered-out " + quoted(kept) + " --report " + quoted(report));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "gaittrust: --filtered-out: expected at least one kept pose to write, got none: all 10 "
            "were dropped (nothing written; without --filtered-out the report is written)\n");
  EXPECT_FALSE(fs::exists(kept));
  EXPECT_FALSE(fs::exists(report));
  // The report alone is still written, and says what happened.
  r = run(args + " --report " + quoted(report));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(slurp(report).find("\"dropped\": 10"), std::string::npos);
  // A graph likewise.
  const auto graph = dir / "two.g2o";
  std::ofstream(graph)
      << "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nEDGE_SE2 0 1 1 0 0 1 0 0 1 0 1\n";
  r = run(replay_args(dir, {}, graph) + " --t0 0 --filtered-out " + quoted(dir / "kept.g2o"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("at least one kept vertex"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "kept.g2o"));
  // One pose kept is a file the readers take.
  r = run(replay_args(dir, {{0.0, 0.05, 1.0}}) + " --t0 0 --filtered-out " + quoted(kept));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(run("ate --estimate " + quoted(kept) + " --groundtruth " + quoted(dir / "ten.tum") +
                " --align none")
                .code,
            0);
}

TEST(GraphOptimizeOutputs, AFailedReportWriteLeavesTheGraphOutputAsItWas) {
  const auto dir = fresh_dir("optimize_outputs");
  const auto in = dir / "two.g2o", out = dir / "out.g2o", report = dir / "r.json";
  std::ofstream(in) << "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1.5 0 0\nEDGE_SE2 0 1 1 0 0 1 0 0 1 0 1\n";
  std::ofstream(out) << "old graph\n";
  std::ofstream(report) << "old report\n";
  const std::string args =
      "graph optimize " + quoted(in) + " --out " + quoted(out) + " --report " + quoted(report);
  // The second output staged fails as a full disk would: neither file changes.
  auto r =
      test_support::run_program("env", "GAITTRUST_FAIL_OUTPUT_AFTER=1 '" GAITTRUST_CLI "' " + args);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("injected failure"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(out), "old graph\n");
  EXPECT_EQ(slurp(report), "old report\n");
  r = run(args);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(out).rfind("VERTEX_SE2 0 ", 0), 0u);
  EXPECT_NE(slurp(report).find("chi2_final"), std::string::npos);
}

// ---- two outputs, one file: one rule for every command (issue 20 §4.6) ----

namespace {

const std::string kGroundTruth = GAITTRUST_SOURCE_DIR "/tests/data/freiburg1_xyz-groundtruth.txt";
const std::string kEstimate = GAITTRUST_SOURCE_DIR "/tests/data/freiburg1_xyz-rgbdslam.txt";

}  // namespace

TEST(SameFileOutputs, EveryCommandRefusesTwoOutputsInOneFile) {
  const auto dir = fresh_dir("same_file_outputs");
  const auto in = dir / "two.g2o";
  std::ofstream(in) << "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1.5 0 0\nEDGE_SE2 0 1 1 0 0 1 0 0 1 0 1\n";
  std::ofstream(dir / "o.g2o") << "old\n";
  fs::create_symlink("o.g2o", dir / "link.json");
  const std::string o = quoted(dir / "o.g2o");
  const std::string replay = replay_args(dir, {{0.2, 0.5, 1.0}}) + " --t0 0";
  struct Case {
    std::string args, option;
  };
  const std::vector<Case> cases{
      {"graph optimize " + quoted(in) + " --out " + o + " --report " + quoted(dir / "." / "o.g2o"),
       "--report"},
      {"graph optimize " + quoted(in) + " --out " + o + " --report " + quoted(dir / "link.json"),
       "--report"},
      {"ape tum " + kGroundTruth + " " + kEstimate + " --plot " + quoted(dir / "same.png") +
           " --save_results " + quoted(dir / "." / "same.png"),
       "--plot"},
      {"rpe tum " + kGroundTruth + " " + kEstimate + " --plot " + quoted(dir / "p.png") +
           " --save_plot " + quoted(dir / "p.png"),
       "--save_plot"},
      {replay + " --filtered-out " + o + " --report " + quoted(dir / "link.json"), "--report"},
      {replay + " --report " + o + " --filtered-out " + quoted(dir / "x.tum") +
           " --optimized-out " + quoted(dir / "x.tum"),
       "--optimized-out"},
  };
  for (const auto& c : cases) {
    const auto r = run(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("gaittrust: " + c.option + ": expected a file other than", 0), 0u)
        << r.err;
    EXPECT_EQ(slurp(dir / "o.g2o"), "old\n") << c.args;
    EXPECT_FALSE(fs::exists(dir / "same.png"));
    EXPECT_FALSE(fs::exists(dir / "p.png"));
  }
}

TEST(SameFileOutputs, PlotAndSavePlotBothGetTheFigure) {
  const auto dir = fresh_dir("plot_and_save_plot");
  const auto r = run("ape tum " + kGroundTruth + " " + kEstimate + " -a --silent --plot " +
                     quoted(dir / "p1.png") + " --save_plot " + quoted(dir / "p2.png"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_GT(fs::file_size(dir / "p1.png"), 1000u);
  EXPECT_TRUE(slurp(dir / "p1.png") == slurp(dir / "p2.png")) << "the two figures differ";
}

// ---- a signal during a long write (issue 20 §4.5) ----

namespace {

// Starts `gaittrust args` with GAITTRUST_STALL_OUTPUT_S set (each temporary waits after it is
// written, as on a slow disk), waits for a temporary to appear in `dir`, sends `sig`, and returns
// the wait status.
int signal_during_write(const std::vector<std::string>& args, const fs::path& dir, int sig) {
  std::vector<std::string> argv_s{GAITTRUST_CLI};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::string stall = "GAITTRUST_STALL_OUTPUT_S=60";
  std::vector<char*> envp{stall.data()};
  for (char** e = environ; *e != nullptr; ++e) envp.push_back(*e);
  envp.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    for (const int s : {SIGTERM, SIGINT, SIGHUP}) {
      std::signal(s, SIG_DFL);  // as a terminal's foreground job has them, whoever runs the test
    }
    const int null = ::open("/dev/null", O_RDWR);
    ::dup2(null, 0);
    ::dup2(null, 1);
    ::execve(GAITTRUST_CLI, argv.data(), envp.data());
    ::_exit(127);
  }
  bool seen = false;
  for (int i = 0; i < 3000 && !seen; ++i) {  // up to 60 s for the command's work
    for (const auto& e : fs::directory_iterator(dir)) {
      seen = seen || e.path().filename().string().find(".tmp.") != std::string::npos;
    }
    if (!seen) ::usleep(20000);
  }
  EXPECT_TRUE(seen) << "no temporary appeared";
  ::kill(pid, sig);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

}  // namespace

TEST(SignalDuringWrite, TemporariesAreRemovedAndTheOldOutputsStay) {
  const auto dir = fresh_dir("signal_write");
  const auto gait = dir / "s.gait.json";
  io::write_gait_file(gait.string(), *find_preset("sidewind"));
  const auto in = dir / "two.g2o";
  std::ofstream(in) << "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1.5 0 0\nEDGE_SE2 0 1 1 0 0 1 0 0 1 0 1\n";
  const auto out = dir / "out.csv", report = dir / "r.json";
  const std::vector<std::vector<std::string>> commands{
      {"curve", "--gait", gait.string(), "--samples", "100000", "--out", out.string()},
      {"sweep", "--gait", gait.string(), "--vary", "lateral.amplitude_rad=0.1:1:20",
       "--threshold-deg", "20", "--samples", "50", "--out", out.string()},
      {"graph", "optimize", in.string(), "--out", out.string(), "--report", report.string()},
  };
  for (const auto& args : commands) {
    for (const int sig : {SIGTERM, SIGINT, SIGHUP}) {
      std::ofstream(out) << "old output\n";
      std::ofstream(report) << "old report\n";
      const int status = signal_during_write(args, dir, sig);
      EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig)
          << args[0] << " signal " << sig << ": status " << status;
      for (const auto& e : fs::directory_iterator(dir)) {
        EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos)
            << args[0] << " signal " << sig << " left " << e.path();
      }
      EXPECT_EQ(slurp(out), "old output\n") << args[0];
      EXPECT_EQ(slurp(report), "old report\n") << args[0];
    }
  }
}
