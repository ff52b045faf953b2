// Timing tables in JSON, CSV and the ROS parameter files: exact round trips (every number, odd
// names, user keys), and strict readers that name the line or key of what is wrong.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <gaittrust/error.hpp>
#include <gaittrust/io/timing_file.hpp>
#include <gaittrust/model/curve.hpp>
#include <gaittrust/text/number_format.hpp>
#include <gaittrust/timing/timing_design.hpp>
#include <gaittrust/trust/trust.hpp>
#include <random>

#include "../support/scratch_files.hpp"
#include "test_support.hpp"

using namespace gaittrust;

namespace {

TimingTable random_table(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(1e-3, 1.0);
  std::uniform_int_distribution<int> knots(0, 40);
  TimingTable t;
  t.gait = "random";
  t.base_cycles_per_s = u(rng) * 7;
  t.max_speed_deg_s = u(rng) * 300;
  t.knot_phase = {0.0};
  t.knot_time_s = {0.0};
  std::vector<double> cuts;
  for (int k = knots(rng); k > 0; --k) cuts.push_back(u(rng) * 0.999);
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  cuts.push_back(1.0);
  for (double c : cuts) {
    t.knot_phase.push_back(c);
    t.knot_time_s.push_back(t.knot_time_s.back() + u(rng) / 3.0);
  }
  t.cycle_time_s = t.knot_time_s.back();
  t.trusted_time_share = u(rng);
  return t;
}

InputError parse_error(const std::string& text) {
  try {
    io::parse_timing(text, "t.timing");
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "t.timing");
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return InputError("", "", "");
}

const char* kGood =
    "{\"format\": \"gaittrust.timing/1\", \"gait\": \"g\", \"sensor\": \"s\", "
    "\"base_cycles_per_s\": 1, \"max_speed_deg_s\": 10, \"cycle_time_s\": 2, "
    "\"trusted_time_share\": 0.5, \"knots\": [{\"phase\": 0, \"time_s\": 0}, "
    "{\"phase\": 0.5, \"time_s\": 1.5}, {\"phase\": 1, \"time_s\": 2}]}";

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return s.replace(pos, from.size(), to);
}

}  // namespace

TEST(TimingFile, JsonAndCsvRoundTripExactly) {
  // Names the CSV comment line must quote: one that reads as a number, one with every
  // separator, an empty one, one that reads as a boolean.
  const std::vector<std::string> odd = {"1", "with space \"quoted\" = # \\", "", "true"};
  std::mt19937 rng(3);
  for (int n = 0; n < 50; ++n) {
    TimingTable t = random_table(rng);
    if (n < 4) t.gait = odd[n];
    if (n == 4) t.user_keys["x-note"] = "{\"by\":\"me\",\"n\":[1,2]}";
    if (n == 5) t.sensor = odd[3];
    for (auto f : {io::TimingFileFormat::json, io::TimingFileFormat::csv,
                   io::TimingFileFormat::yaml, io::TimingFileFormat::ros2}) {
      const std::string text = io::format_timing(t, f);
      const TimingTable back = io::parse_timing(text, "rt");
      EXPECT_EQ(back, t) << text;
      EXPECT_EQ(io::format_timing(back, f), text);
    }
  }
}

// Tables the designer makes (thousands of knots at awkward phases and times, from random gaits,
// limits and rates) round-trip exactly through every text format, and the C++ header carries
// every knot as the shortest decimal that reads back as the same double.
TEST(TimingFile, DesignedTablesRoundTripExactly) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> share(0.05, 0.6), squeeze(0.02, 0.9), base(0.2, 3.0);
  std::uniform_int_distribution<int> samples(24, 2000);
  for (int n = 0; n < 12; ++n) {
    const Gait g = test_support::random_gait(rng);
    const DeviationCurve c = compute_curve(g, samples(rng));
    std::vector<double> d = c.deviation_deg;
    std::sort(d.begin(), d.end());
    TrustRule rule;
    rule.threshold_deg = d[static_cast<std::size_t>(share(rng) * (d.size() - 1))];
    rule.samples = c.samples;
    const TrustTable trust = make_trust_table(c, rule, g.name);
    const double rate = base(rng);
    const double limit =
        TimingDesigner(c, trust, 1.0).peak_trusted_speed_deg_s(rate, false) * squeeze(rng);
    const TimingTable t = TimingDesigner(c, trust, limit).design(rate, g.name, "head_camera");
    ASSERT_GT(t.knot_phase.size(), 2u) << n;
    for (auto f : {io::TimingFileFormat::json, io::TimingFileFormat::csv,
                   io::TimingFileFormat::yaml, io::TimingFileFormat::ros2}) {
      const std::string text = io::format_timing(t, f);
      EXPECT_EQ(io::parse_timing(text, "rt"), t) << n;
    }
    const std::string header = io::format_timing(t, io::TimingFileFormat::cpp);
    for (std::size_t k = 0; k < t.knot_phase.size(); ++k) {
      for (double v : {t.knot_phase[k], t.knot_time_s[k]}) {
        const std::string text = io::format_number(v);
        EXPECT_EQ(std::strtod(text.c_str(), nullptr), v);
        EXPECT_NE(header.find(text), std::string::npos) << text;
      }
    }
  }
}

TEST(TimingFile, WritesAndReadsFiles) {
  std::mt19937 rng(4);
  const TimingTable t = random_table(rng);
  for (const char* name : {"a.timing.json", "a.timing.csv", "a.timing.yaml"}) {
    const auto path = (test_support::scratch() / name).string();
    io::write_timing_file(path, t, io::table_file_format_for_path(path));
    EXPECT_EQ(io::read_timing_file(path), t);
  }
  EXPECT_EQ(io::table_file_format_for_path("x.hpp"), io::TimingFileFormat::cpp);
  EXPECT_EQ(io::parse_table_file_format("csv", "--format"), io::TimingFileFormat::csv);
  EXPECT_EQ(io::table_file_format_for_path("x.yml"), io::TimingFileFormat::yaml);
  EXPECT_EQ(io::parse_table_file_format("ros2", "--format"), io::TimingFileFormat::ros2);
  EXPECT_THROW(io::parse_table_file_format("xml", "--format"), InputError);
}

TEST(TimingFile, TheGoodDocumentReads) {
  const TimingTable t = io::parse_timing(kGood, "t.timing");
  EXPECT_EQ(t.knot_phase, (std::vector<double>{0, 0.5, 1}));
  EXPECT_EQ(t.time_at(0.5), 1.5);
  EXPECT_EQ(t.time_at(0.75), 1.75);
  EXPECT_EQ(t.phase_at(0.75), 0.25);
  EXPECT_EQ(t.phase_at(2.75), 0.25);   // the warp repeats every cycle
  EXPECT_EQ(t.phase_at(-0.25), 0.75);  // and before phase 0
  EXPECT_EQ(t.time_at(-0.25), 1.75);
  EXPECT_EQ(t.rate_cycles_per_s(0.2), 0.5 / 1.5);
  EXPECT_EQ(t.rate_cycles_per_s(0.5), 1.0);
}

TEST(TimingFile, JsonErrorsNameTheKey) {
  const std::pair<std::string, std::string> cases[] = {
      {replaced(kGood, "timing/1", "timing/2"), "key format"},
      {replaced(kGood, "\"gait\"", "\"gate\""), "key gate"},
      {replaced(kGood, "\"cycle_time_s\": 2", "\"cycle_time_s\": \"2\""), "key cycle_time_s"},
      {replaced(kGood, "\"base_cycles_per_s\": 1", "\"base_cycles_per_s\": 0"),
       "key base_cycles_per_s"},
      {replaced(kGood, "\"max_speed_deg_s\": 10, ", ""), "key max_speed_deg_s"},
      {replaced(kGood, "\"trusted_time_share\": 0.5", "\"trusted_time_share\": 1.5"),
       "key trusted_time_share"},
      {replaced(kGood, "\"phase\": 0.5", "\"phase\": 1.5"), "key knots[1].phase"},
      {replaced(kGood, "\"time_s\": 1.5", "\"time_s\": 0"), "key knots[1].time_s"},
      {replaced(kGood, "\"phase\": 0, \"time_s\": 0", "\"phase\": 0, \"time_s\": 0.1"),
       "key knots[0].time_s"},
      {replaced(kGood, "\"phase\": 1, \"time_s\": 2", "\"phase\": 1, \"time_s\": 2.5"),
       "key knots[2].time_s"},
      {replaced(kGood, "\"phase\": 1,", "\"phase\": 0.9,"), "key knots[2].phase"},
      {replaced(kGood, "\"phase\": 0.5, \"time_s\": 1.5", "\"phase\": 0.5"), "key knots[1].time_s"},
      {replaced(kGood, "{\"phase\": 0.5, \"time_s\": 1.5}",
                "{\"phase\": 0.5, \"time_s\": 1.5, "
                "\"speed\": 1}"),
       "key knots[1].speed"},
  };
  for (const auto& [text, where] : cases) {
    const InputError e = parse_error(text);
    EXPECT_NE(e.where().find(where), std::string::npos) << e.what() << "\n" << text;
  }
  EXPECT_NE(parse_error("").where().find("line 1"), std::string::npos);
  EXPECT_NE(parse_error("phase,time_s\n0,0\n").where().find("line 1"), std::string::npos);
  EXPECT_NE(parse_error("{\"format\": \"gaittrust.timing/1\",\n  oops}").where().find("line 2"),
            std::string::npos);
}

TEST(TimingFile, CsvErrorsNameTheLine) {
  const std::string head =
      "# gaittrust.timing/1 gait=g sensor=s base_cycles_per_s=1 max_speed_deg_s=10 "
      "cycle_time_s=2 trusted_time_share=0.5\n";
  const std::string good = head + "phase,time_s\n0,0\n0.5,1.5\n1,2\n";
  EXPECT_EQ(io::parse_timing(good, "t"), io::parse_timing(kGood, "t"));
  EXPECT_EQ(io::parse_timing(replaced(good, "\n", "\r\n"), "t"), io::parse_timing(kGood, "t"));
  const std::pair<std::string, std::string> cases[] = {
      {replaced(good, "phase,time_s", "phase,time"), "line 2"},
      {replaced(good, "0.5,1.5", "0.5,x"), "line 4"},
      {replaced(good, "0.5,1.5", "0.5,1.5,3"), "line 4"},
      {replaced(good, "0.5,1.5", "0.5,nan"), "line 4"},
      {replaced(good, "0.5,1.5", "0.5,2.5"), "line 5"},  // the next knot is then not later
      {replaced(good, "0.5,1.5", "0.5,0"), "line 4"},
      {replaced(good, "cycle_time_s=2", "cycle_time_s=two"), "line 1"},
      {replaced(good, "gait=g", "gait=g gait=h"), "line 1"},
      {replaced(good, "gait=g", "gait"), "line 1"},
      {replaced(good, "gait=g", "colour=red"), "line 1"},
      {replaced(good, "gait=g", "gait=\"open"), "line 1"},
      {replaced(good, " trusted_time_share=0.5", ""), "line 1"},
      {head + "phase,time_s\n0,0\n", "line 1"},  // one knot
  };
  for (const auto& [text, where] : cases) {
    const InputError e = parse_error(text);
    EXPECT_EQ(e.where().rfind(where, 0), 0u) << e.what() << "\n" << text;
  }
}

TEST(TimingFile, RosParameterFilesNameTheLine) {
  const TimingTable good = io::parse_timing(kGood, "t");
  const std::string yaml = io::format_timing(good, io::TimingFileFormat::yaml);
  const std::string ros2 = io::format_timing(good, io::TimingFileFormat::ros2, "/robot/timing");
  // rosparam (YAML 1.1) reads "1" as an integer: every real carries a decimal point.
  EXPECT_NE(yaml.find("base_cycles_per_s: 1.0\n"), std::string::npos) << yaml;
  EXPECT_NE(ros2.find("/robot/timing:\n  ros__parameters:\n"), std::string::npos) << ros2;
  EXPECT_NE(ros2.find("phase: [0.0, 0.5, 1.0]"), std::string::npos) << ros2;
  EXPECT_EQ(io::parse_timing(yaml, "t"), good);
  EXPECT_EQ(io::parse_timing(ros2, "t"), good);
  const std::pair<std::string, std::string> cases[] = {
      {replaced(yaml, "cycle_time_s: 2.0", "cycle_time_s: two"), "line 6, key cycle_time_s"},
      {replaced(yaml, "time_s: 1.5", "time_s: 0.0"), "line 12, key knots[1].time_s"},
      {replaced(yaml, "gait: \"g\"", "gate: \"g\""), "line 2, key gate"},
      {replaced(yaml, "knots:", "knots: [\n"), "line 10"},
      {replaced(ros2, "time_s: [0.0, 1.5, 2.0]", "time_s: [0.0, 1.5]"),
       "line 12, key knots.time_s"},
      {replaced(ros2, "time_s: [0.0, 1.5, 2.0]", "time_s: 2.0"), "line 12, key knots.time_s"},
      {replaced(ros2, "time_s: [0.0, 1.5, 2.0]", "time_s: [0.0, 1.5, 2.0]\n      speed: [1]"),
       "line 13, key knots.speed"},
      {replaced(ros2, "    format:", "    formatted: 1\n    format:"), "line 3, key formatted"},
      {"- 1\n- 2\n", "line 1"},
  };
  for (const auto& [text, where] : cases) {
    const InputError e = parse_error(text);
    EXPECT_EQ(e.where().rfind(where, 0), 0u) << e.what() << "\n" << text;
  }
}
