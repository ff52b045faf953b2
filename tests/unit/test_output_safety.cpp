// Output safety, as a property over every subcommand that writes a file: pointed at an existing
// file, a symlink to one, a read-only file or a character device, a command writes through (the
// link stays a link, the mode is kept, the device stays a device); and when its write fails
// (GAITTRUST_FAIL_OUTPUT_AFTER=0 makes the atomic writer fail after the temporary is written) it
// exits 2 with one line, the old file keeps its contents and mode, and no temporary is left.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "../support/run_program.hpp"
#include "../support/shared_helpers.hpp"

namespace fs = std::filesystem;
using test_support::run;
using test_support::slurp;

using test_support::quoted;

namespace {

struct Command {
  std::string name;
  std::string args;  // everything but `--out FILE`; @GAIT@, @G2O@, @CSV@ stand for the inputs
};

void PrintTo(const Command& c, std::ostream* os) {
  *os << c.name;
}

// The inputs the commands read, written once per test process.
const fs::path& inputs() {
  static const fs::path dir = [] {
    const auto d = test_support::fresh_dir("output_safety_inputs");
    const auto r = run("preset slither --out '" + (d / "g.gait.json").string() + "'");
    EXPECT_EQ(r.code, 0) << r.err;
    std::ofstream(d / "g.g2o") << "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\n"
                                  "EDGE_SE2 0 1 1 0 0 1 0 0 1 0 1\n";
    std::ofstream(d / "t.csv") << "x,y\n0,1\n1,2\n";
    return d;
  }();
  return dir;
}

// The list is made when tests register (and when they are only listed): no program runs then.
std::vector<Command> writing_commands() {
  const std::string gait = "--gait @GAIT@";
  std::vector<Command> out = {
      {"preset", "preset sidewind"},
      {"curve", "curve " + gait + " --samples 200"},
      {"sweep", "sweep " + gait +
                    " --vary lateral.amplitude_rad=0.2:0.6:3 --threshold-deg 10 "
                    "--samples 100 --threads 1"},
      {"render", "render " + gait + " --size 200x150"},
      {"plot", "plot --csv @CSV@ --x x --y y --size 200x150"},
      {"graph convert", "graph convert @G2O@"},
  };
  for (const std::string format : {"json", "csv", "yaml", "cpp"}) {
    out.push_back({"trust " + format,
                   "trust " + gait + " --threshold-deg 10 --samples 200 --format " + format});
  }
  return out;
}

std::string with_inputs(std::string args) {
  for (const auto& [mark, file] : {std::pair<std::string, std::string>{"@GAIT@", "g.gait.json"},
                                   {"@G2O@", "g.g2o"},
                                   {"@CSV@", "t.csv"}}) {
    if (const auto at = args.find(mark); at != std::string::npos) {
      args.replace(at, mark.size(), quoted(inputs() / file));
    }
  }
  return args;
}

// `gaittrust ARGS --out OUT`, with the atomic writer told to fail every output if `failing`.
test_support::RunResult run_to(const Command& c, const fs::path& out, bool failing = false) {
  const std::string args = with_inputs(c.args) + " --out " + quoted(out);
  if (!failing) {
    return run(args);
  }
  return test_support::run_program("env",
                                   "GAITTRUST_FAIL_OUTPUT_AFTER=0 '" GAITTRUST_CLI "' " + args);
}

std::string slug(std::string s) {
  for (char& c : s) {
    if (c == ' ') {
      c = '_';
    }
  }
  return s;
}

unsigned mode_of(const fs::path& p) {
  struct stat st {};
  EXPECT_EQ(::stat(p.c_str(), &st), 0) << p;
  return st.st_mode & 07777;
}

bool is_char_device(const fs::path& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISCHR(st.st_mode);
}

std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    out.insert(e.path().filename().string());
  }
  return out;
}

bool one_line(const std::string& err) {
  return !err.empty() && err.find('\n') == err.size() - 1;
}

// A null device of our own where we may make one (as root), so that a writer that replaced
// devices could not take the machine's /dev/null with it; /dev/null otherwise.
fs::path null_device(const fs::path& dir) {
  const auto node = dir / "null";
  if (::mknod(node.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0) {
    return node;
  }
  return "/dev/null";
}

class OutputSafety : public testing::TestWithParam<Command> {};

// Figures are PNG by one rule (cli.md): their files end in .png; a device needs no name.
std::string ext(const Command& c) {
  return c.name == "render" || c.name == "plot" ? ".png" : "";
}

std::string test_name(const testing::TestParamInfo<Command>& info) {
  return slug(info.param.name);
}

}  // namespace

TEST_P(OutputSafety, WritesThroughExistingFilesLinksReadOnlyFilesAndDevices) {
  const Command& c = GetParam();
  const auto dir = test_support::fresh_dir("output_safety_ok_" + slug(c.name));
  // What the command writes to a new file is what it must write through each kind of target.
  const std::string e = ext(c);
  const auto fresh = dir / ("fresh" + e);
  const auto ref = run_to(c, fresh);
  ASSERT_EQ(ref.code, 0) << c.args << ": " << ref.err;
  const std::string expected = slurp(fresh);
  ASSERT_FALSE(expected.empty());

  const auto existing = dir / ("existing" + e), target = dir / ("target" + e),
             link = dir / ("link" + e), read_only = dir / ("read_only" + e);
  std::ofstream(existing) << "old\n";
  std::ofstream(target) << "old\n";
  std::ofstream(read_only) << "old\n";
  fs::permissions(existing, fs::perms(0640));
  fs::permissions(target, fs::perms(0600));
  fs::permissions(read_only, fs::perms(0444));
  fs::create_symlink(target.filename(), link);

  for (const auto& [out, kept_mode] :
       std::vector<std::pair<fs::path, unsigned>>{{existing, 0640}, {read_only, 0444}}) {
    const auto r = run_to(c, out);
    EXPECT_EQ(r.code, 0) << out << ": " << r.err;
    EXPECT_EQ(slurp(out), expected) << out;
    EXPECT_EQ(mode_of(out), kept_mode) << out;
  }
  const auto via_link = run_to(c, link);
  EXPECT_EQ(via_link.code, 0) << via_link.err;
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(slurp(target), expected);
  EXPECT_EQ(mode_of(target), 0600u);

  const auto device = null_device(dir);
  const auto to_device = run_to(c, device);
  EXPECT_EQ(to_device.code, 0) << to_device.err;
  EXPECT_TRUE(is_char_device(device)) << device;

  const std::set<std::string> expected_names = {"fresh" + e, "existing" + e, "target" + e,
                                                "link" + e, "read_only" + e};
  std::set<std::string> left = names_in(dir);
  left.erase("null");
  EXPECT_EQ(left, expected_names) << "a temporary was left";
}

TEST_P(OutputSafety, AFailedWriteLeavesEveryOldFileAsItWas) {
  const Command& c = GetParam();
  const auto dir = test_support::fresh_dir("output_safety_fail_" + slug(c.name));
  const std::string e = ext(c);
  const auto existing = dir / ("existing" + e), target = dir / ("target" + e),
             link = dir / ("link" + e), read_only = dir / ("read_only" + e);
  std::ofstream(existing) << "old existing\n";
  std::ofstream(target) << "old target\n";
  std::ofstream(read_only) << "old read-only\n";
  fs::permissions(existing, fs::perms(0640));
  fs::permissions(target, fs::perms(0600));
  fs::permissions(read_only, fs::perms(0444));
  fs::create_symlink(target.filename(), link);
  const auto device = null_device(dir);
  const std::set<std::string> before = names_in(dir);

  for (const auto& out : {existing, link, read_only}) {
    const auto r = run_to(c, out, true);
    EXPECT_EQ(r.code, 2) << c.name << " -> " << out << ": " << r.err;
    EXPECT_TRUE(one_line(r.err)) << r.err;
    EXPECT_NE(r.err.find("injected"), std::string::npos) << r.err;
  }
  EXPECT_EQ(slurp(existing), "old existing\n");
  EXPECT_EQ(slurp(target), "old target\n");
  EXPECT_EQ(slurp(read_only), "old read-only\n");
  EXPECT_EQ(mode_of(existing), 0640u);
  EXPECT_EQ(mode_of(target), 0600u);
  EXPECT_EQ(mode_of(read_only), 0444u);
  EXPECT_TRUE(fs::is_symlink(link));

  // A device is written in place, never staged, so the injected failure (which strikes staged
  // outputs) does not reach it: it takes the bytes and stays a device.
  const auto r = run_to(c, device, true);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(is_char_device(device)) << device;

  EXPECT_EQ(names_in(dir), before) << "a temporary was left, or a file appeared";
}

INSTANTIATE_TEST_SUITE_P(EveryWritingCommand, OutputSafety, testing::ValuesIn(writing_commands()),
                         test_name);
