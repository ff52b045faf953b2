// YAML tables (trust and timing, ROS 1 and ROS 2 shapes) against hostile documents: aliases that
// multiply (anchors referencing anchors), aliases to themselves, nesting grown by aliases, and
// text after the first document. Each is an error naming the file and line, quickly.
#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <gaittrust/error.hpp>
#include <gaittrust/io/timing_file.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <string>

using namespace gaittrust;

namespace {

const std::string kTrustYaml = R"(format: "gaittrust.trust/1"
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
)";

std::string timing_yaml() {
  TimingTable t;
  t.gait = "g";
  t.base_cycles_per_s = 1.0;
  t.max_speed_deg_s = 100.0;
  t.knot_phase = {0.0, 1.0};
  t.knot_time_s = {0.0, 1.0};
  t.cycle_time_s = 1.0;
  return io::format_timing(t, io::TimingFileFormat::yaml);
}

std::string ros2_trust_yaml() {
  return io::format_trust(io::parse_trust(kTrustYaml, "t.yaml"), io::TrustFileFormat::ros2);
}

// The readers of every YAML shape, each given the table's text plus `extra` lines.
struct Reader {
  std::string name;
  std::function<void(const std::string&)> read;
  std::string base;
};

std::vector<Reader> readers() {
  return {
      {"trust.yaml", [](const std::string& t) { io::parse_trust(t, "t.trust.yaml"); }, kTrustYaml},
      {"timing.yaml", [](const std::string& t) { io::parse_timing(t, "t.timing.yaml"); },
       timing_yaml()},
  };
}

std::string yaml_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Level 0 is a flow sequence of `width` strings; each further level repeats the one below
// `width` times: width^levels nodes from a few hundred bytes.
std::string alias_bomb(int width, int levels) {
  std::string out;
  for (int level = 0; level < levels; ++level) {
    out += "x-l" + std::to_string(level) + ": &l" + std::to_string(level) + " [";
    for (int i = 0; i < width; ++i) {
      out += (i ? ", " : "") +
             (level == 0 ? std::string("\"lol\"") : "*l" + std::to_string(level - 1));
    }
    out += "]\n";
  }
  return out;
}

TEST(YamlDocuments, AliasBombIsAnErrorNamingFileAndLineAtOnce) {
  // 10^7 strings (the issue's 721-byte bomb has 10^9): today's readers copy them all.
  for (const auto& r : readers()) {
    const auto start = std::chrono::steady_clock::now();
    const std::string msg = yaml_error_of([&] { r.read(r.base + alias_bomb(10, 8)); });
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_NE(msg.find(r.name), std::string::npos) << r.name << ": " << msg;
    EXPECT_NE(msg.find("line "), std::string::npos) << msg;
    EXPECT_NE(msg.find("aliases"), std::string::npos) << msg;
    EXPECT_LT(s, 5.0) << r.name;
  }
}

TEST(YamlDocuments, WideBombsOfOtherShapesAreErrorsToo) {
  // Maps instead of sequences, long scalars instead of many nodes.
  const std::string long_text(100000, 'a');
  const std::string maps = "x-a: &a {k0: \"" + long_text + "\"}\nx-b: &b {" + [] {
    std::string s;
    for (int i = 0; i < 20; ++i) s += (i ? ", k" : "k") + std::to_string(i) + ": *a";
    return s;
  }() + "}\n";
  for (const auto& r : readers()) {
    const std::string msg = yaml_error_of([&] { r.read(r.base + maps); });
    EXPECT_NE(msg.find("aliases"), std::string::npos) << r.name << ": " << msg;
  }
}

TEST(YamlDocuments, TooManyAliasesAreAnError) {
  std::string many = "x-a: &a 1\nx-b: [";
  for (int i = 0; i < 10001; ++i) many += i ? ", *a" : "*a";
  many += "]\n";
  for (const auto& r : readers()) {
    const std::string msg = yaml_error_of([&] { r.read(r.base + many); });
    EXPECT_NE(msg.find("at most 10000 aliases"), std::string::npos) << r.name << ": " << msg;
  }
}

TEST(YamlDocuments, AnAliasInsideItsOwnAnchorIsAnError) {
  for (const auto& r : readers()) {
    for (const char* extra : {"x-a: &a [1, *a]\n", "x-a: &a {b: [*a]}\n"}) {
      const std::string msg = yaml_error_of([&] { r.read(r.base + extra); });
      EXPECT_NE(msg.find("alias"), std::string::npos) << r.name << ": " << msg;
    }
  }
}

TEST(YamlDocuments, NestingGrownByAliasesIsBounded) {
  // Each anchor nests 60 levels around the one before: 60 deep in the text, 600 expanded.
  std::string chain;
  for (int k = 0; k < 10; ++k) {
    chain += "x-" + std::to_string(k) + ": &n" + std::to_string(k) + " " + std::string(60, '[') +
             (k ? "*n" + std::to_string(k - 1) : std::string("1")) + std::string(60, ']') + "\n";
  }
  for (const auto& r : readers()) {
    const std::string msg = yaml_error_of([&] { r.read(r.base + chain); });
    EXPECT_NE(msg.find("nested at most"), std::string::npos) << r.name << ": " << msg;
  }
}

TEST(YamlDocuments, ModestAliasesStillRead) {
  const TrustTable plain = io::parse_trust(kTrustYaml + "x-a: [1, 2]\nx-b: [1, 2]\n", "a.yaml");
  const TrustTable aliased = io::parse_trust(kTrustYaml + "x-a: &a [1, 2]\nx-b: *a\n", "b.yaml");
  EXPECT_EQ(plain.user_keys, aliased.user_keys);
  EXPECT_EQ(aliased.user_keys.at("x-b"), "[1,2]");
}

TEST(YamlDocuments, TextAfterTheFirstDocumentIsAnError) {
  std::vector<Reader> all = readers();
  all.push_back({"trust.ros2.yaml",
                 [](const std::string& t) { io::parse_trust(t, "t.trust.ros2.yaml"); },
                 ros2_trust_yaml()});
  for (const auto& r : all) {
    for (const char* extra : {"---\ngarbage: [\n", "---\n\"unclosed\n", "---\na: 1\n", "---\n",
                              "...\n---\n- 1\n", "--- [1, 2]\n"}) {
      const std::string msg = yaml_error_of([&] { r.read(r.base + extra); });
      EXPECT_NE(msg.find(r.name), std::string::npos) << r.name << " + " << extra << ": " << msg;
      EXPECT_NE(msg.find("line "), std::string::npos) << msg;
    }
    EXPECT_EQ(yaml_error_of([&] { r.read(r.base + "...\n"); }), "") << r.name;
    EXPECT_EQ(yaml_error_of([&] { r.read("---\n" + r.base + "...\n\n"); }), "") << r.name;
  }
}

TEST(YamlDocuments, MessagesOfRos2FilesNameKeysBelowRosParameters) {
  std::string text = ros2_trust_yaml();
  text.replace(text.find("threshold_deg: 14.36"), 20, "threshold_deg: abc");
  const std::string msg = yaml_error_of([&] { io::parse_trust(text, "t.yaml"); });
  EXPECT_NE(msg.find("key rule.threshold_deg"), std::string::npos) << msg;
  EXPECT_NE(msg.find("line "), std::string::npos) << msg;
}

}  // namespace
