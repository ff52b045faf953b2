// Bad input: every malformed gait file or trust table is an InputError that names the source and
// the key path or line, with what was expected. Never a crash.
#include <gtest/gtest.h>

#include <gaittrust/error.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/io/point_cloud_file.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <string>

using namespace gaittrust;

namespace {

const char* kGoodGait = R"({
  "format": "gaittrust.gait/1",
  "name": "t",
  "robot": { "joints": 16, "module_length_m": 0.0639, "first_joint": "lateral",
             "camera_mount": { "pitch_deg": 0.0, "yaw_deg": 0.0 } },
  "lateral": { "offset_rad": 0.0, "amplitude_rad": 0.6, "amplitude_slope_rad": 0.0,
               "spatial_freq_rad": 0.29217, "temporal_multiplier": 1 },
  "dorsal":  { "offset_rad": 0.0, "amplitude_rad": 0.6, "amplitude_slope_rad": 0.0,
               "spatial_freq_rad": 0.29217, "temporal_multiplier": 1 },
  "dorsal_phase_shift_rad": 2.35619,
  "temporal_freq_rad_s": 3.14159
})";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

struct BadCase {
  std::string name;
  std::string text;
  std::string where;  // must appear in the message
};

// Readable test names instead of byte dumps.
void PrintTo(const BadCase& c, std::ostream* os) {
  *os << c.name;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(GaitErrors, GoodFileParses) {
  EXPECT_NO_THROW(io::parse_gait(kGoodGait, "good.gait.json"));
}

class BadGait : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadGait, NamesFileAndKeyOrLine) {
  const BadCase& c = GetParam();
  const std::string msg = message_of([&] { io::parse_gait(c.text, "bad.gait.json"); });
  EXPECT_EQ(msg.rfind("bad.gait.json: ", 0), 0u) << msg;
  EXPECT_NE(msg.find(c.where), std::string::npos) << msg;
  EXPECT_NE(msg.find("expected"), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

const std::string G = kGoodGait;
INSTANTIATE_TEST_SUITE_P(
    Cases, BadGait,
    ::testing::Values(
        BadCase{"empty", "", "line 1"}, BadCase{"whitespace", "  \n ", "line 1"},
        BadCase{"truncated", G.substr(0, G.size() / 2), "line "},
        BadCase{"not_object", "[1, 2]", "document"},
        BadCase{"missing_format", replace(G, R"("format": "gaittrust.gait/1",)", ""), "key format"},
        BadCase{"wrong_format", replace(G, "gaittrust.gait/1", "gaittrust.gait/2"), "key format"},
        BadCase{"missing_robot", replace(G, R"("robot": {)", R"("x-robot": {)"), "key robot"},
        BadCase{"missing_joints", replace(G, R"("joints": 16,)", ""), "key robot.joints"},
        BadCase{"joints_string", replace(G, R"("joints": 16)", R"("joints": "16")"),
                "key robot.joints"},
        BadCase{"joints_float", replace(G, R"("joints": 16)", R"("joints": 16.5)"),
                "key robot.joints"},
        BadCase{"joints_too_few", replace(G, R"("joints": 16)", R"("joints": 1)"),
                "key robot.joints"},
        BadCase{"joints_too_many", replace(G, R"("joints": 16)", R"("joints": 257)"),
                "key robot.joints"},
        BadCase{"joints_huge", replace(G, R"("joints": 16)", R"("joints": 99999999999999999999)"),
                "key robot.joints"},
        BadCase{"length_zero", replace(G, "0.0639", "0"), "key robot.module_length_m"},
        BadCase{"length_negative", replace(G, "0.0639", "-1"), "key robot.module_length_m"},
        BadCase{"first_joint_enum",
                replace(G, R"("first_joint": "lateral")", R"("first_joint": "sideways")"),
                "key robot.first_joint"},
        BadCase{"first_joint_type",
                replace(G, R"("first_joint": "lateral")", R"("first_joint": 1)"),
                "key robot.first_joint"},
        BadCase{"pitch_range", replace(G, R"("pitch_deg": 0.0)", R"("pitch_deg": 270)"),
                "key robot.camera_mount.pitch_deg"},
        BadCase{"mount_unknown",
                replace(G, R"("yaw_deg": 0.0)", R"("yaw_deg": 0.0, "roll_deg": 1)"),
                "key robot.camera_mount.roll_deg"},
        BadCase{"unknown_top", replace(G, R"("name": "t",)", R"("name": "t", "speed": 2,)"),
                "key speed"},
        BadCase{"unknown_wave",
                replace(G, R"("offset_rad": 0.0, "amplitude_rad": 0.6,)",
                        R"("offset_rad": 0.0, "amplitud_rad": 0.6,)"),
                "key lateral.amplitud_rad"},
        BadCase{
            "both_spatial_units",
            replace(
                G, R"("spatial_freq_rad": 0.29217, "temporal_multiplier": 1 },
  "dorsal")",
                R"("spatial_freq_rad": 0.29217, "spatial_freq_cycles": 0.0465, "temporal_multiplier": 1 },
  "dorsal")"),
            "key lateral.spatial_freq_cycles"},
        BadCase{"amplitude_string",
                replace(G, R"("amplitude_rad": 0.6)", R"("amplitude_rad": "0.6")"),
                "key lateral.amplitude_rad"},
        BadCase{"amplitude_null", replace(G, R"("amplitude_rad": 0.6)", R"("amplitude_rad": null)"),
                "key lateral.amplitude_rad"},
        BadCase{"amplitude_bool", replace(G, R"("amplitude_rad": 0.6)", R"("amplitude_rad": true)"),
                "key lateral.amplitude_rad"},
        BadCase{"amplitude_huge",
                replace(G, R"("amplitude_rad": 0.6)", R"("amplitude_rad": 1e300)"),
                "key lateral.amplitude_rad"},
        BadCase{"amplitude_overflow",
                replace(G, R"("amplitude_rad": 0.6)", R"("amplitude_rad": 1e999)"), "line 6"},
        BadCase{"nan_literal", replace(G, R"("amplitude_rad": 0.6)", R"("amplitude_rad": NaN)"),
                "line 6"},
        BadCase{"multiplier_zero",
                replace(G, R"("temporal_multiplier": 1 },
  "dorsal")",
                        R"("temporal_multiplier": 0 },
  "dorsal")"),
                "key lateral.temporal_multiplier"},
        BadCase{"multiplier_float",
                replace(G, R"("temporal_multiplier": 1 },
  "dorsal")",
                        R"("temporal_multiplier": 1.5 },
  "dorsal")"),
                "key lateral.temporal_multiplier"},
        BadCase{"dorsal_not_object", replace(G, R"("dorsal":  {)", R"("dorsal": 3, "x-d": {)"),
                "key dorsal"},
        BadCase{"missing_dorsal", replace(G, R"("dorsal":  {)", R"("x-dorsal": {)"), "key dorsal"},
        BadCase{"shift_huge", replace(G, "2.35619", "12345"), "key dorsal_phase_shift_rad"},
        BadCase{"temporal_huge", replace(G, "3.14159", "1e12"), "key temporal_freq_rad_s"},
        BadCase{"duplicate_key", replace(G, R"("name": "t",)", R"("name": "t", "name": "u",)"),
                "key name"},
        BadCase{"trailing_garbage", G + "}", "line 12"},
        BadCase{"name_not_string", replace(G, R"("name": "t")", R"("name": 5)"), "key name"}),
    [](const auto& info) { return info.param.name; });

TEST(GaitErrors, UserKeysAreKept) {
  const Gait g =
      io::parse_gait(replace(G, R"("name": "t",)", R"("name": "t", "x-note": {"by": "me"},)"), "g");
  ASSERT_EQ(g.user_keys.size(), 1u);
  EXPECT_EQ(g.user_keys.at("x-note"), R"({"by":"me"})");
}

TEST(GaitErrors, CyclesAreAcceptedInsteadOfRadians) {
  const Gait g =
      io::parse_gait(replace(G, R"("spatial_freq_rad": 0.29217, "temporal_multiplier": 1 },
  "dorsal")",
                             R"("spatial_freq_cycles": 0.125, "temporal_multiplier": 1 },
  "dorsal")"),
                     "g");
  EXPECT_DOUBLE_EQ(g.lateral.spatial_freq_rad, 2 * std::numbers::pi * 0.125);
}

TEST(GaitErrors, MissingFileIsAnInputError) {
  const std::string msg = message_of([] { io::read_gait_file("/nonexistent/dir/x.gait.json"); });
  EXPECT_NE(msg.find("/nonexistent/dir/x.gait.json"), std::string::npos) << msg;
}

// ---- trust tables ----

const char* kGoodTrust = R"({
  "format": "gaittrust.trust/1",
  "gait": "sidewind",
  "sensor": "head_camera",
  "kind": "step",
  "rule": { "threshold_deg": 14.36, "max_speed_deg_s": null, "samples": 1000 },
  "default": 0.0,
  "intervals": [ { "begin": 0.341, "end": 0.351, "trust": 1.0 },
                 { "begin": 0.841, "end": 0.851, "trust": 1.0 } ]
})";
const std::string T = kGoodTrust;

const std::string kGoodCsv =
    "# gaittrust.trust/1 gait=sidewind sensor=head_camera kind=step default=0 threshold_deg=14.36 "
    "max_speed_deg_s=null samples=1000\nbegin,end,trust\n0.341,0.351,1\n0.841,0.851,1\n";

const std::string kGoodYaml = R"(format: "gaittrust.trust/1"
gait: "sidewind"
sensor: "head_camera"
kind: "step"
rule:
  threshold_deg: 14.36
  max_speed_deg_s: ~
  samples: 1000
default: 0
intervals:
  - begin: 0.341
    end: 0.351
    trust: 1
  - begin: 0.841
    end: 0.851
    trust: 1
)";

TEST(TrustErrors, GoodFilesParseToTheSameTable) {
  const auto a = io::parse_trust(T, "a.json");
  EXPECT_EQ(io::parse_trust(kGoodCsv, "a.csv"), a);
  EXPECT_EQ(io::parse_trust(kGoodYaml, "a.yaml"), a);
}

class BadTrust : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadTrust, NamesFileAndKeyOrLine) {
  const BadCase& c = GetParam();
  const std::string msg = message_of([&] { io::parse_trust(c.text, "bad.trust"); });
  EXPECT_EQ(msg.rfind("bad.trust: ", 0), 0u) << msg;
  EXPECT_NE(msg.find(c.where), std::string::npos) << msg;
  EXPECT_NE(msg.find("expected"), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadTrust,
    ::testing::Values(
        BadCase{"empty", "", "line 1"}, BadCase{"truncated_json", T.substr(0, 120), "line "},
        BadCase{"wrong_format", replace(T, "gaittrust.trust/1", "gaittrust.trust/9"), "key format"},
        BadCase{"kind_enum", replace(T, R"("kind": "step")", R"("kind": "steps")"), "key kind"},
        BadCase{"missing_kind", replace(T, R"("kind": "step",)", ""), "key kind"},
        BadCase{"missing_intervals", replace(T, R"("intervals")", R"("x-intervals")"),
                "key intervals"},
        BadCase{"begin_out_of_range", replace(T, R"("begin": 0.341)", R"("begin": 1.341)"),
                "key intervals[0].begin"},
        BadCase{"begin_string", replace(T, R"("begin": 0.341)", R"("begin": "0.341")"),
                "key intervals[0].begin"},
        BadCase{"trust_above_one",
                replace(T, R"("end": 0.351, "trust": 1.0)", R"("end": 0.351, "trust": 1.5)"),
                "key intervals[0].trust"},
        BadCase{"overlap", replace(T, R"("begin": 0.841)", R"("begin": 0.345)"),
                "key intervals[1]"},
        BadCase{"unsorted",
                replace(T, R"("begin": 0.841, "end": 0.851)", R"("begin": 0.141, "end": 0.151)"),
                "key intervals[1].begin"},
        BadCase{"empty_interval", replace(T, R"("end": 0.351)", R"("end": 0.341)"),
                "key intervals[0]"},
        BadCase{
            "unknown_key",
            replace(T, R"("sensor": "head_camera",)", R"("sensor": "head_camera", "color": 1,)"),
            "key color"},
        BadCase{"unknown_rule_key",
                replace(T, R"("samples": 1000)", R"("samples": 1000, "margin": 2)"),
                "key rule.margin"},
        BadCase{
            "two_rules",
            replace(T, R"("threshold_deg": 14.36,)", R"("threshold_deg": 14.36, "window": 0.01,)"),
            "key rule.threshold_deg"},
        BadCase{"rule_samples_small", replace(T, R"("samples": 1000)", R"("samples": 2)"),
                "key rule.samples"},
        BadCase{"default_range", replace(T, R"("default": 0.0)", R"("default": -1)"),
                "key default"},
        BadCase{"sampled_without_samples", replace(T, R"("kind": "step")", R"("kind": "sampled")"),
                "key samples"},
        BadCase{"sampled_bad_value",
                R"({"format": "gaittrust.trust/1", "kind": "sampled", "samples": [0, 0.5, 2]})",
                "key samples[2]"},
        BadCase{"sampled_string_value",
                R"({"format": "gaittrust.trust/1", "kind": "sampled", "samples": [0, "a"]})",
                "key samples[1]"},
        BadCase{"csv_bad_comment", "# something else\nbegin,end,trust\n", "line 1"},
        BadCase{"csv_bad_header", replace(kGoodCsv, "begin,end,trust", "start,stop,trust"),
                "line 2"},
        BadCase{"csv_short_row", replace(kGoodCsv, "0.841,0.851,1", "0.841,0.851"), "line 4"},
        BadCase{"csv_not_number", replace(kGoodCsv, "0.841,0.851,1", "0.841,abc,1"), "line 4"},
        BadCase{"csv_nan", replace(kGoodCsv, "0.841,0.851,1", "nan,0.851,1"), "line 4"},
        BadCase{"csv_range", replace(kGoodCsv, "0.841,0.851,1", "0.841,0.851,7"), "line 4"},
        BadCase{"csv_bad_kind", replace(kGoodCsv, "kind=step", "kind=ramp"), "line 1, key kind"},
        BadCase{"csv_duplicate_key", replace(kGoodCsv, "sensor=head_camera", "sensor=a sensor=b"),
                "line 1"},
        BadCase{"yaml_syntax", "format: [unclosed\n", "line "},
        BadCase{"yaml_not_map", "- 1\n- 2\n", "line 1"},
        BadCase{"yaml_bad_begin", replace(kGoodYaml, "begin: 0.841", "begin: 3"),
                "line 14, key intervals[1].begin"},
        BadCase{"yaml_nan", replace(kGoodYaml, "threshold_deg: 14.36", "threshold_deg: .nan"),
                "key rule.threshold_deg"},
        BadCase{
            "yaml_unknown_key",
            replace(kGoodYaml, "sensor: \"head_camera\"", "sensor: \"head_camera\"\ncolour: red"),
            "line 4, key colour"},
        // Found by fuzz_trust_reader: invalid UTF-8 in a CSV or YAML string made the JSON writer
        // throw (std::terminate in the fuzzer) instead of an InputError.
        BadCase{"csv_invalid_utf8", replace(kGoodCsv, "gait=sidewind", "gait=sidew\x97\x91\x9b"),
                "line 1"},
        BadCase{"yaml_invalid_utf8", replace(kGoodYaml, "gait: \"sidewind\"", "gait: \"side\xc3\""),
                "line 2"},
        // Found by fuzz_trust_reader in CI: a YAML null or complex key threw YAML::BadConversion
        // out of the reader (a crash) instead of an InputError.
        BadCase{"yaml_null_key", "? ? ", "line 1"},
        BadCase{"yaml_complex_key", "? [a, b]\n: 1\n", "line 1"},
        BadCase{"yaml_duplicate",
                replace(kGoodYaml, "sensor: \"head_camera\"", "sensor: \"a\"\nsensor: \"b\""),
                "key sensor"}),
    [](const auto& info) { return info.param.name; });

TEST(TrustErrors, ValidUtf8NamesAreKept) {
  const auto t =
      io::parse_trust(replace(kGoodCsv, "gait=sidewind", "gait=s\xc3\xa9rpent"), "u.csv");
  EXPECT_EQ(t.gait, "s\xc3\xa9rpent");
}

// The vertex count and the point numbers are whole tokens: a count that is not a number was
// once read as 0 points, and "1-2" as the two numbers 1 and -2.
TEST(PointCloudErrors, CountsAndNumbersAreWholeTokens) {
  const std::string head = "ply\nformat ascii 1.0\nelement vertex ";
  const std::string props =
      "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\n"
      "property uchar green\nproperty uchar blue\nend_header\n";
  EXPECT_EQ(io::parse_ply_ascii(head + "1" + props + "1 -2 3 4 5 6\n", "ok.ply").positions.size(),
            1u);
  for (const std::string count : {"abc", "1x", "1.0", "+1", ""}) {
    EXPECT_NE(message_of([&] {
                io::parse_ply_ascii(head + count + props, "c.ply");
              }).find("c.ply: line 3"),
              std::string::npos)
        << "count '" << count << "'";
  }
  for (const std::string row : {"1-2 3 4 5 6", "1,2,3,4,5,6", "1 2 3 4 5", "1 2 3 4 5 x"}) {
    EXPECT_NE(message_of([&] {
                io::parse_ply_ascii(head + "1" + props + row + "\n", "p.ply");
              }).find("p.ply: line 11: expected x y z r g b numbers"),
              std::string::npos)
        << "row '" << row << "'";
  }
}
