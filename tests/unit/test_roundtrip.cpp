// Write then read gives the same gait and the same table, for every format; presets on disk equal
// the built-in ones.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <gaittrust/error.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <nlohmann/json.hpp>
#include <random>

#include "../support/scratch_files.hpp"
#include "test_support.hpp"

using namespace gaittrust;

TEST(RoundTrip, GaitFiles) {
  std::mt19937 rng(41);
  std::vector<Gait> gaits = presets();
  for (int i = 0; i < 30; ++i) gaits.push_back(test_support::random_gait(rng, 2 + i * 8));
  gaits.back().user_keys["x-note"] = R"({"lab":"biorobotics","n":[1,2]})";
  gaits.back().user_keys["robot.x-serial"] = R"("SN-42")";
  gaits.back().user_keys["lateral.x-why"] = R"("tuned by hand")";
  gaits.back().name = "quotes \" and \\ and unicode \u00e9";
  for (const Gait& g : gaits) {
    const Gait back = io::parse_gait(io::format_gait(g), "mem");
    EXPECT_EQ(back, g) << g.name;
    EXPECT_EQ(io::format_gait(back), io::format_gait(g));
  }
}

TEST(RoundTrip, ShippedPresetFilesEqualBuiltInPresets) {
  const std::filesystem::path dir = GAITTRUST_SOURCE_DIR "/assets/gaits";
  std::size_t found = 0;
  for (const Gait& g : presets()) {
    const auto path = dir / (g.name + ".gait.json");
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    EXPECT_EQ(io::read_gait_file(path.string()), g) << path;
    ++found;
  }
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    files += e.path().extension() == ".json";
  EXPECT_EQ(files, found) << "every file in assets/gaits is a preset";
}

namespace {

std::vector<TrustTable> sample_tables() {
  std::mt19937 rng(43);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<TrustTable> tables;
  for (const Gait& g : presets()) {
    const auto curve = compute_curve(g, 1000);
    TrustRule th;
    th.threshold_deg = curve.min_deviation_deg() + 2.0;
    tables.push_back(make_trust_table(curve, th, g.name));
    th.max_speed_deg_s = 300.0;
    tables.push_back(make_trust_table(curve, th, g.name));
    TrustRule w;
    w.kind = TrustRuleKind::window;
    w.window = 0.013;
    tables.push_back(make_trust_table(curve, w, g.name));
    TrustRule s;
    s.kind = TrustRuleKind::smooth;
    s.full_deg = curve.min_deviation_deg() + 1;
    s.zero_deg = curve.min_deviation_deg() + 10;
    tables.push_back(make_trust_table(curve, s, g.name));
  }
  TrustTable hand;  // hand-written: no rule, fractional trust, a default, user keys
  hand.gait = "my gait";
  hand.sensor = "imu";
  hand.default_trust = 0.25;
  hand.intervals = {{0.1, 0.2, 0.5}, {0.3, 0.35, 1.0}, {0.9, 0.05, 0.75}};
  hand.user_keys["x-author"] = R"("me")";
  tables.push_back(hand);
  TrustTable all;
  all.gait = "all";
  all.intervals = {{0.0, 1.0, 1.0}};
  tables.push_back(all);
  TrustTable none;
  none.gait = "none";
  tables.push_back(none);
  TrustTable sampled;
  sampled.kind = TrustKind::sampled;
  sampled.gait = "random=samples";
  for (int i = 0; i < 37; ++i) sampled.samples.push_back(u(rng));
  tables.push_back(sampled);
  return tables;
}

}  // namespace

TEST(RoundTrip, TrustTablesInEveryReadableFormat) {
  for (const auto& t : sample_tables()) {
    for (auto f :
         {io::TrustFileFormat::json, io::TrustFileFormat::csv, io::TrustFileFormat::yaml}) {
      const std::string text = io::format_trust(t, f);
      const TrustTable back = io::parse_trust(text, "mem");
      EXPECT_EQ(back, t) << t.gait << " format " << static_cast<int>(f) << "\n" << text;
      EXPECT_EQ(io::format_trust(back, f), text);
    }
  }
}

TEST(RoundTrip, FilesOnDiskViaAtomicWrite) {
  const auto dir = std::filesystem::temp_directory_path() / "gaittrust_roundtrip";
  std::filesystem::create_directories(dir);
  const auto tables = sample_tables();
  io::write_trust_file((dir / "t.trust.yaml").string(), tables[0], io::TrustFileFormat::yaml);
  EXPECT_EQ(io::read_trust_file((dir / "t.trust.yaml").string()), tables[0]);
  io::write_gait_file((dir / "g.gait.json").string(), presets()[1]);
  EXPECT_EQ(io::read_gait_file((dir / "g.gait.json").string()), presets()[1]);
  // No temporary file is left behind.
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
  }
  std::filesystem::remove_all(dir);
}

// The write fails midway: the temporary file is open and partly written when the file size limit
// (RLIMIT_FSIZE, SIGXFSZ ignored) makes write() fail. The old file must survive whole and no
// temporary may be left beside it.
TEST(AtomicWrite, FailureMidwayKeepsTheOldFileAndLeavesNoTemporary) {
  const auto dir = test_support::fresh_dir("atomic_failure");
  const auto path = (dir / "out.json").string();
  io::write_file_atomically(path, "old contents");
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  rlimit small = saved;
  small.rlim_cur = 4096;  // the new content is 1 MiB: the first 4 KiB land, then write() fails
  const auto saved_handler = std::signal(SIGXFSZ, SIG_IGN);
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string message = "(no error)";
  try {
    io::write_file_atomically(path, std::string(1 << 20, 'x'));
  } catch (const OutputError& e) {
    message = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, saved_handler);
  EXPECT_NE(message.find("cannot write " + path), std::string::npos) << message;
  EXPECT_EQ(test_support::slurp(path), "old contents");
  std::vector<std::string> left;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    left.push_back(e.path().filename().string());
  }
  EXPECT_EQ(left, std::vector<std::string>{"out.json"});
  // A folder that does not exist fails before anything is written.
  EXPECT_THROW(io::write_file_atomically((dir / "missing" / "out.json").string(), "x"),
               OutputError);
}

TEST(AtomicWrite, ReplacesExistingContentWhole) {
  const auto path = (std::filesystem::temp_directory_path() / "gaittrust_atomic.txt").string();
  io::write_file_atomically(path, "old content that is longer");
  io::write_file_atomically(path, "new");
  EXPECT_EQ(io::read_text_file(path), "new");
  std::filesystem::remove(path);
}

// Names (gait, sensor) and user values that read as something else unquoted: JSON literals and
// numbers, arrays and objects, quotes, '=' and '#', spaces, backslashes, non-ASCII text. Each
// comes back as the same string from every format.
TEST(RoundTrip, TrustTableNamesThatLookLikeOtherValues) {
  const std::vector<std::string> names = {
      "true",  "false",  "null",      "1e5",       "1",  "-0",   "0.5",         "-1.5e-300",
      "1e999", "NaN",    "Infinity",  "[1]",       "[]", "{}",   "{\"a\":1}",   "\"quoted\"",
      "\"",    "a\"b",   "a=b",       "=",         "#",  "# x",  "back\\slash", "two words",
      " lead", "trail ", "tab\there", "caf\u00e9", "[",  "{",    "]",           ",",
      "a,b",   "~",      ".nan",      "yes",       "no", "0x10", "'single'",    "-"};
  for (const auto& name : names) {
    TrustTable t;
    t.gait = name;
    t.sensor = name;
    t.intervals = {{0.1, 0.2, 1.0}};
    t.user_keys["x-name"] = nlohmann::json(name).dump();
    for (auto f : {io::TrustFileFormat::json, io::TrustFileFormat::csv, io::TrustFileFormat::yaml,
                   io::TrustFileFormat::ros2}) {
      const std::string text = io::format_trust(t, f);
      TrustTable back;
      try {
        back = io::parse_trust(text, "mem");
      } catch (const InputError& e) {
        ADD_FAILURE() << "'" << name << "' format " << static_cast<int>(f) << ": " << e.what()
                      << "\n"
                      << text;
        continue;
      }
      EXPECT_EQ(back, t) << "'" << name << "' format " << static_cast<int>(f) << "\n" << text;
    }
  }
}
