// What a new user trips over (issue 20 section 2): each case as the user typed it, and the rule
// behind it tried on other instances.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <gaittrust/error.hpp>
#include <gaittrust/io/g2o_file.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/io/recorded_curve_csv.hpp>
#include <gaittrust/io/simulation_report_file.hpp>
#include <gaittrust/io/timing_file.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/model/curve.hpp>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/sim/simulation_folder.hpp>
#include <gaittrust/slam/graph_algebra.hpp>
#include <gaittrust/slam/recorded_curve.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <gaittrust/text/output_path.hpp>
#include <gaittrust/trust/filter.hpp>
#include <gaittrust/trust/trust.hpp>
#include <gaittrust/trust/untrusted_table.hpp>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "../support/run_program.hpp"
#include "../support/shared_helpers.hpp"

using namespace gaittrust;
namespace fs = std::filesystem;

namespace {

using Result = test_support::RunResult;
using test_support::fresh_dir;
using test_support::run;
using test_support::slurp;

std::string sidewind_file() {
  static const std::string path = [] {
    const auto p = (test_support::scratch() / "first_use_sidewind.gait.json").string();
    io::write_gait_file(p, *find_preset("sidewind"));
    return p;
  }();
  return path;
}

int lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

}  // namespace

// `simulate --out sim/`: the folder sim in the current folder, new or replaced, as without the
// slash (it was "its folder sim does not exist", or the staged folder inside sim and
// "exchange: Invalid argument" after the whole run).
TEST(OutputPathSlash, SimulationFolderWithATrailingSlashIsTheFolder) {
  const fs::path d = fresh_dir("slash_sim");
  for (const std::string given : {"sim/", "sim//", "sim/"}) {  // new, then replaced twice
    const std::string target = (d / given).string();
    EXPECT_EQ(check_simulation_output(target), d / "sim") << given;
    SimulationFolderWrite write(target);
    EXPECT_EQ(write.staged().dir.parent_path(), d) << write.staged().dir;
    std::ofstream(write.staged().report()) << "{}";
    ASSERT_NO_THROW(write.commit()) << given;
    EXPECT_TRUE(fs::is_regular_file(d / "sim" / "report.json")) << given;
  }
  // Nothing left beside or inside it.
  EXPECT_EQ(std::distance(fs::directory_iterator(d), {}), 1);
  EXPECT_EQ(std::distance(fs::directory_iterator(d / "sim"), {}), 1);
}

TEST(OutputPathSlash, FileOutputsNormaliseTheSameWay) {
  const fs::path d = fresh_dir("slash_file");
  const std::string given = (d / "t.json/").string();
  EXPECT_NO_THROW(io::check_output_path(given));
  io::write_file_atomically(given, "x");
  EXPECT_EQ(slurp(d / "t.json"), "x");
  io::OutputBatch batch;
  batch.add((d / "u.json//").string(), "y");
  batch.commit();
  EXPECT_EQ(slurp(d / "u.json"), "y");
  // A folder stays a folder, slash or not.
  fs::create_directories(d / "folder");
  EXPECT_THROW(io::check_output_path((d / "folder/").string()), OutputError);
  EXPECT_EQ(io::normalize_output_path("/"), "/");
  EXPECT_EQ(io::normalize_output_path("///"), "/");
  EXPECT_EQ(io::normalize_output_path("a/b//"), "a/b");
  // Through the programs: every command's output goes through the same rule.
  const Result r = run("preset sidewind --out " + test_support::quoted(d / "p.gait.json/"));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::is_regular_file(d / "p.gait.json"));
  const Result t = run("trust --gait " + test_support::quoted(sidewind_file()) +
                       " --window 0.01 --out " + test_support::quoted(d / "w.csv/"));
  EXPECT_EQ(t.code, 0) << t.err;
  EXPECT_TRUE(fs::is_regular_file(d / "w.csv"));
}

// CLI11's typo message points at the subcommand's own help and names the nearest option.
TEST(UsageErrors, TypoNamesTheNearestOptionAndTheSubcommandsHelp) {
  const std::string gait = test_support::quoted(sidewind_file());
  struct Case {
    std::string args, suggestion, help;
  };
  for (const Case& c :
       {Case{"trust --gaitt " + gait + " --window 0.01", "did you mean --gait?",
             "(see gaittrust trust --help)"},
        Case{"curve --gait " + gait + " --samlpes 10", "did you mean --samples?",
             "(see gaittrust curve --help)"},
        Case{"timing --gait " + gait + " --thresh=10 --blur-px 5 --cycles-per-s 1",
             "did you mean --threshold-deg?", "(see gaittrust timing --help)"},
        Case{"graph info x.g2o --dimensoin 2", "", "(see gaittrust graph info --help)"},
        Case{"sweep --preset sidewind --threshold-deg 5", "", "(see gaittrust sweep --help)"}}) {
    const Result r = run(c.args);
    EXPECT_EQ(r.code, 2) << c.args;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(c.help), std::string::npos) << c.args << "\n" << r.err;
    if (!c.suggestion.empty()) {
      EXPECT_NE(r.err.find(c.suggestion), std::string::npos) << c.args << "\n" << r.err;
    }
  }
  // Far from every option: no guess.
  const Result far = run("curve --gait " + gait + " --zzzzzzzzzz");
  EXPECT_EQ(far.err.find("did you mean"), std::string::npos) << far.err;
}

#if GAITTRUST_HAVE_SIMULATOR
// One prefix: "gaittrust simulate: expected ...", not "gaittrust simulate: simulate: ...".
TEST(UsageErrors, SimulateSaysItsNameOnce) {
  const Result r =
      run("simulate --gait " + test_support::quoted(sidewind_file()) + " --out sim_never");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.rfind("gaittrust simulate: expected --trust", 0), 0u) << r.err;
  EXPECT_EQ(r.err.find("simulate: simulate"), std::string::npos) << r.err;
  const Result typo = run("simulate --gait " + test_support::quoted(sidewind_file()) +
                          " --treshold-deg 5 --out sim_never");
  EXPECT_NE(typo.err.find("did you mean --threshold-deg?"), std::string::npos) << typo.err;
  EXPECT_NE(typo.err.find("(see gaittrust simulate --help)"), std::string::npos) << typo.err;
}
#endif

namespace {

// The suggested setting in a "trusts no phase" warning ("a threshold of 14.02 deg trusts some").
std::optional<std::string> suggested(const std::string& err, const std::string& what) {
  const std::regex re("a " + what + " of ([0-9.e+-]+) deg");
  std::smatch m;
  if (!std::regex_search(err, m, re)) {
    return std::nullopt;
  }
  return m[1].str();
}

}  // namespace

// `trust --threshold-deg 10` on sidewind (least deviation 14.01 deg) trusted nothing in silence.
TEST(UntrustedTable, SaysSoWithTheLeastDeviationAndASettingThatTrustsSome) {
  const std::string gait = "--gait " + test_support::quoted(sidewind_file());
  const Result r = run("trust " + gait + " --threshold-deg 10");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("gaittrust: warning: the trust table trusts no phase"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("least deviation is 14.01 deg"), std::string::npos) << r.err;
  const auto t = suggested(r.err, "threshold");
  ASSERT_TRUE(t) << r.err;
  // The suggestion trusts some, and nothing less on its grid does.
  const Result ok = run("trust " + gait + " --threshold-deg " + *t + " --format csv");
  EXPECT_EQ(ok.code, 0);
  EXPECT_TRUE(ok.err.empty()) << ok.err;
  EXPECT_NE(ok.out.find("\n0."), std::string::npos) << ok.out;  // an interval row
  EXPECT_FALSE(run("trust " + gait + " --threshold-deg " + std::to_string(std::stod(*t) - 0.01))
                   .err.empty());
  // Other rules of the class: a smooth rule whose zero is below the curve, and a speed limit that
  // removes every trusted phase; a rule that trusts some stays silent.
  const Result smooth = run("trust " + gait + " --smooth 2 8");
  EXPECT_EQ(smooth.code, 0);
  const auto z = suggested(smooth.err, "zero");
  ASSERT_TRUE(z) << smooth.err;
  EXPECT_TRUE(run("trust " + gait + " --smooth 2 " + *z).err.empty());
  const Result speed = run("trust " + gait + " --window 0.02 --max-speed-deg-s 0.001");
  EXPECT_EQ(speed.code, 0);
  const std::regex max_speed("a max speed of ([0-9.e+-]+) deg/s");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(speed.err, m, max_speed)) << speed.err;
  EXPECT_TRUE(run("trust " + gait + " --window 0.02 --max-speed-deg-s " + m[1].str()).err.empty());
  EXPECT_TRUE(run("trust " + gait + " --threshold-deg 20").err.empty());
  // Through the library's own call, as Python's trust_table uses it.
  const Gait g = *find_preset("sidewind");
  TrustRule rule;
  rule.kind = TrustRuleKind::threshold;
  rule.threshold_deg = 10;
  const DeviationCurve curve = compute_curve(g, rule.samples);
  EXPECT_FALSE(explain_untrusted_table(curve, rule, make_trust_table(curve, rule, "")).empty());
  rule.threshold_deg = 20;
  EXPECT_TRUE(explain_untrusted_table(curve, rule, make_trust_table(curve, rule, "")).empty());
}

namespace {

const std::string kPngSignature = "\x89PNG\r\n\x1a\n";

// `gaittrust ARGS` run in `dir` (so that a file named "-" would land there).
Result run_in(const fs::path& dir, const std::string& args) {
  return test_support::run_program(
      "/bin/sh", "-c \"cd '" + dir.string() + "' && exec '" GAITTRUST_CLI "' " + args + "\"");
}

std::string tum_data(const std::string& name) {
  return test_support::quoted(std::string(GAITTRUST_SOURCE_DIR) + "/tests/data/" + name);
}

}  // namespace

// `render --out -` and `plot --out -` wrote a file named "-": everywhere else "-" is stdout.
TEST(Figures, DashIsStandardOutputForEveryFigure) {
  const fs::path d = fresh_dir("figures_dash");
  std::ofstream(d / "t.csv") << "x,y\n1,2\n2,3\n3,1\n";
  const std::string gait = test_support::quoted(sidewind_file());
  for (const std::string& args :
       {"render --gait " + gait + " --size 300x200 --out -",
        std::string("plot --csv t.csv --x x --y y --size 300x200 --out -"),
        "ape tum " + tum_data("freiburg1_xyz-groundtruth.txt") + " " +
            tum_data("freiburg1_xyz-rgbdslam.txt") + " -a --silent --plot -"}) {
    const Result r = run_in(d, args);
    EXPECT_EQ(r.code, 0) << args << "\n" << r.err;
    EXPECT_EQ(r.out.substr(0, 8), kPngSignature) << args;
    EXPECT_FALSE(fs::exists(d / "-")) << args;
  }
  // Standard output holds one output: the statistics and a figure there is an error.
  const Result both = run_in(d, "ape tum " + tum_data("freiburg1_xyz-groundtruth.txt") + " " +
                                    tum_data("freiburg1_xyz-rgbdslam.txt") + " --plot -");
  EXPECT_EQ(both.code, 2);
  EXPECT_NE(both.err.find("--silent"), std::string::npos) << both.err;
}

// `render --out fig.jpg` wrote PNG bytes under a .jpg name, `ape --plot r.jpg` was refused: one
// rule, checked before any work.
TEST(Figures, OneExtensionRuleForEveryFigure) {
  const fs::path d = fresh_dir("figures_ext");
  std::ofstream(d / "t.csv") << "x,y\n1,2\n2,3\n";
  const std::string gait = test_support::quoted(sidewind_file());
  const std::string ape = "ape tum " + tum_data("freiburg1_xyz-groundtruth.txt") + " " +
                          tum_data("freiburg1_xyz-rgbdslam.txt") + " -a ";
  for (const char* bad : {"fig.jpg", "fig.jpeg", "fig", "fig.png.txt", "fig.pn"}) {
    for (const std::string& args : {"render --gait " + gait + " --out " + bad,
                                    std::string("plot --csv t.csv --x x --y y --out ") + bad,
                                    ape + "--plot " + bad, ape + "--save_plot " + bad}) {
      const Result r = run_in(d, args);
      EXPECT_EQ(r.code, 2) << args;
      EXPECT_NE(r.err.find("expected a .png file or - for standard output"), std::string::npos)
          << args << "\n"
          << r.err;
      EXPECT_FALSE(fs::exists(d / bad)) << args;
    }
  }
  for (const char* good : {"a.png", "b.PNG", "c.Png"}) {
    const Result r = run_in(d, "render --gait " + gait + " --size 300x200 --out " + good);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(slurp(d / good).substr(0, 8), kPngSignature) << good;
  }
}

// Every subcommand that takes --gait FILE takes --preset NAME (only summary did).
TEST(GaitOptions, EveryCommandTakingAGaitFileTakesAPresetName) {
  std::vector<std::string> with_gait;
  for (const std::string cmd : {"curve", "trust", "timing", "sweep", "summary", "render", "replay",
                                "simulate", "plot", "ate", "graph optimize"}) {
    if (std::string(cmd) == "simulate" && !GAITTRUST_HAVE_SIMULATOR) {
      continue;
    }
    const Result help = run(cmd + " --help");
    if (help.out.find("--gait") != std::string::npos) {
      with_gait.push_back(cmd);
      EXPECT_NE(help.out.find("--preset"), std::string::npos) << cmd << "\n" << help.out;
    }
  }
  EXPECT_GE(with_gait.size(), 7u);
  // The same output from a preset as from its file.
  const std::string file = "--gait " + test_support::quoted(sidewind_file());
  for (const std::string& rest :
       {std::string("curve --samples 50"), std::string("trust --window 0.01"),
        std::string("timing --threshold-deg 20 --blur-px 5 --cycles-per-s 1 --format csv"),
        std::string("sweep --vary lateral.amplitude_rad=0.2:0.4:3 --threshold-deg 15 "
                    "--samples 100"),
        std::string("summary"), std::string("render --size 300x200 --out -")}) {
    const auto space = rest.find(' ');
    const std::string cmd = rest.substr(0, space);
    const std::string tail = space == std::string::npos ? "" : rest.substr(space);
    const Result a = run(cmd + " " + file + tail);
    const Result b = run(cmd + " --preset sidewind" + tail);
    EXPECT_EQ(a.code, 0) << rest << a.err;
    EXPECT_EQ(b.code, 0) << rest << b.err;
    EXPECT_EQ(a.out, b.out) << rest;
    const Result both = run(cmd + " " + file + " --preset sidewind" + tail);
    EXPECT_EQ(both.code, 2) << rest;
    const Result unknown = run(cmd + " --preset nosuch" + tail);
    EXPECT_EQ(unknown.code, 2) << rest;
    EXPECT_NE(unknown.err.find("--preset"), std::string::npos) << unknown.err;
    EXPECT_NE(unknown.err.find("'nosuch'"), std::string::npos) << unknown.err;
  }
}

namespace {

std::string all_trusted_table() {
  static const std::string path = [] {
    const auto p = (test_support::scratch() / "first_use_all.trust.json").string();
    EXPECT_EQ(
        run("trust --preset sidewind --threshold-deg 180 --out " + test_support::quoted(p)).code,
        0);
    return p;
  }();
  return path;
}

}  // namespace

// replay on a graph without --stamps took vertex ids as times in silence; --gait without --t0
// silently used 0.
TEST(ReplayInputs, VertexIdTimesAndAMissingT0AreNamed) {
  const std::string graph = tum_data("pose3example.txt");
  const std::string trust = " --trust " + test_support::quoted(all_trusted_table());
  const Result r = run("replay --trajectory " + graph + " --preset sidewind --t0 0" + trust);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("warning"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--stamps"), std::string::npos) << r.err;
  const fs::path stamps = test_support::scratch() / "first_use.stamps";
  {
    std::ofstream s(stamps);
    for (int id = 0; id < 5; ++id) s << id << " " << 100 + id << "\n";
  }
  const Result stamped = run("replay --trajectory " + graph + " --stamps " +
                             test_support::quoted(stamps) + " --preset sidewind --t0 0" + trust);
  EXPECT_EQ(stamped.code, 0) << stamped.err;
  EXPECT_EQ(stamped.err.find("--stamps"), std::string::npos) << stamped.err;
  for (const std::string& gait :
       {"--gait " + test_support::quoted(sidewind_file()), std::string("--preset sidewind")}) {
    const Result no_t0 = run("replay --trajectory " + graph + " --stamps " +
                             test_support::quoted(stamps) + " " + gait + trust);
    EXPECT_EQ(no_t0.code, 2) << gait;
    EXPECT_EQ(no_t0.err.rfind("gaittrust: --t0: expected --t0 S", 0), 0u) << no_t0.err;
  }
}

// An empty bin of a recorded curve has no number but its phase and cycles, even when a pose step
// crossed it (formats.md: `0.5,,,,,0`).
TEST(RecordedCurveCsv, AnEmptyBinHasEveryMeasureEmpty) {
  RecordedCurve curve;
  curve.cycles_per_s = 0.5;
  curve.cycles = 2;
  curve.poses_used = 10;
  curve.bins.resize(4);
  for (RecordedBin& b : curve.bins) {
    b.cycles = 2;
    b.deviation_deg = b.deviation_min_deg = b.deviation_max_deg = 10;
    b.speed_cycles = 2;
    b.angular_speed_deg_s = 5;
  }
  curve.bins[2].cycles = 0;
  curve.bins[2].speed_cycles = 1;  // a step crossed it, no cycle reached it
  const std::string text = io::format_recorded_curve_csv(curve, "+z", "travel");
  EXPECT_NE(text.find("\n0.5,,,,,0\n"), std::string::npos) << text;
}

// `timing --average-cycles-per-s` may need a base rate no robot can run: said, with the limit.
TEST(TimingSanity, UntrustedPhasesFasterThanTheLimitAreWarned) {
  const std::string gait = "--gait " + test_support::quoted(sidewind_file());
  // 8 px of blur at 20 deg: the trusted phases take nearly all of the 1.3 s cycle (base 1031).
  const Result fast = run("timing " + gait +
                          " --threshold-deg 20 --blur-px 8 "
                          "--average-cycles-per-s 0.77 --format csv");
  EXPECT_EQ(fast.code, 0) << fast.err;
  EXPECT_NE(fast.err.find("gaittrust: warning: the untrusted phases run at"), std::string::npos)
      << fast.err;
  EXPECT_NE(fast.err.find("sanity limit of 5 cycles/s"), std::string::npos) << fast.err;
  const Result given = run("timing " + gait + " --threshold-deg 20 --blur-px 5 --cycles-per-s 6");
  EXPECT_NE(given.err.find("sanity limit"), std::string::npos) << given.err;
  const Result sane = run("timing " + gait + " --threshold-deg 20 --blur-px 5 --cycles-per-s 1");
  EXPECT_EQ(sane.code, 0);
  EXPECT_EQ(sane.err.find("warning"), std::string::npos) << sane.err;
}

namespace {

// Three 2D vertices in a chain; edge 1 -> 2's information has the eigenvalues -1, 3, 1.
std::string indefinite_graph() {
  const auto p = test_support::scratch() / "first_use_indefinite.g2o";
  std::ofstream(p) << "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nVERTEX_SE2 2 2.1 0.1 0\n"
                      "EDGE_SE2 0 1 1 0 0 1 0 0 1 0 1\n"
                      "EDGE_SE2 1 2 1 0 0 1 2 0 1 0 1\n";
  return p.string();
}

}  // namespace

// graph optimize refused an indefinite information block (SE-Sync's cubicle.g2o) with no way on.
TEST(IndefiniteInformation, TheErrorNamesAWayOnAndClippingTakesIt) {
  const fs::path d = fresh_dir("indefinite");
  const std::string in = test_support::quoted(indefinite_graph());
  const Result refused =
      run("graph optimize " + in + " --out " + test_support::quoted(d / "o.g2o"));
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.err.find("line 5: expected a positive semi-definite"), std::string::npos)
      << refused.err;
  EXPECT_NE(refused.err.find("--clip-information"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(d / "o.g2o"));
  const Result clipped =
      run("graph optimize " + in + " --clip-information --out " +
          test_support::quoted(d / "o.g2o") + " --report " + test_support::quoted(d / "r.json"));
  ASSERT_EQ(clipped.code, 0) << clipped.err;
  EXPECT_NE(clipped.err.find("set 1 negative eigenvalue of 1 edge"), std::string::npos)
      << clipped.err;
  // The written graph reads and optimises without the option; its clipped block is PSD.
  EXPECT_EQ(run("graph optimize " + test_support::quoted(d / "o.g2o") + " --out " +
                test_support::quoted(d / "p.g2o"))
                .code,
            0);
  PoseGraph g = io::parse_g2o(slurp(d / "o.g2o"), "o.g2o");
  EXPECT_EQ(clip_negative_information(g).edges, 0);
  // Replay takes the same option.
  const std::string replay = "replay --trajectory " + in + " --preset sidewind --t0 0 --trust " +
                             test_support::quoted(all_trusted_table());
  const Result replay_refused = run(replay);
  EXPECT_EQ(replay_refused.code, 2);
  EXPECT_NE(replay_refused.err.find("--clip-information"), std::string::npos) << replay_refused.err;
  const Result replay_clipped = run(replay + " --clip-information");
  EXPECT_EQ(replay_clipped.code, 0) << replay_clipped.err;
  EXPECT_NE(replay_clipped.err.find("set 1 negative eigenvalue of 1 edge"), std::string::npos);
  // A positive semi-definite graph is left exactly as it was.
  PoseGraph psd = io::parse_g2o(slurp(std::string(GAITTRUST_SOURCE_DIR) + "/tests/data/intel.g2o"),
                                "intel.g2o");
  const PoseGraph before = psd;
  EXPECT_EQ(clip_negative_information(psd).edges, 0);
  EXPECT_EQ(io::format_g2o(psd), io::format_g2o(before));
}

// conventions.md section 7: scale_information(R.inverse(), g) deduced Eigen::Inverse<...> and did
// not compile (docs_cpp_blocks compiles the block itself).
TEST(FilterHelpers, AcceptAnyEigenExpression) {
  const Eigen::Matrix3d R = Eigen::Matrix3d::Identity() * 0.01;
  const Eigen::Matrix3d info = scale_information(R.inverse(), 0.25);
  EXPECT_NEAR(info(0, 0), 25.0, 1e-9);
  const std::optional<Eigen::Matrix3d> r = scale_covariance(R * 1.0, 0.25);
  ASSERT_TRUE(r);
  EXPECT_NEAR((*r)(1, 1), 0.04, 1e-12);
  EXPECT_DOUBLE_EQ(scale_information(2.0, 0.5), 1.0);
}

namespace {

std::string doc(const std::string& name) {
  return slurp(std::string(GAITTRUST_SOURCE_DIR) + "/docs/" + name);
}

// The line of a markdown table whose first cell starts with `start`.
std::string table_row(const std::string& text, const std::string& start) {
  const auto at = text.find("\n| " + start);
  return at == std::string::npos ? "" : text.substr(at + 1, text.find('\n', at + 1) - at - 1);
}

}  // namespace

// docs/cli.md's timing row lists every format the command takes (it said json|csv|cpp), and
// formats.md's schema table the simulation format simulate writes (it said /1).
TEST(DocsAgreeWithTheCode, FormatListsAndSchemaNames) {
  const std::string cli = doc("cli.md");
  for (const std::string cmd : {"`timing", "`trust"}) {
    const std::string row = table_row(cli, cmd);
    ASSERT_FALSE(row.empty()) << cmd;
    for (const std::string f : {"json", "csv", "yaml", "ros2", "cpp"}) {
      EXPECT_NO_THROW(io::parse_table_file_format(f, "test"));  // one list for both tables
      EXPECT_NE(row.find(f), std::string::npos) << cmd << " row lacks " << f << ":\n" << row;
    }
  }
  const std::string row = table_row(doc("formats.md"), "simulation report");
  EXPECT_NE(row.find(std::string(io::kSimulationReportFormat)), std::string::npos) << row;
}
