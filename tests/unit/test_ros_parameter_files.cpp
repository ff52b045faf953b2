// Trust tables as ROS parameter files: the ROS 1 YAML (no nulls, every real with a decimal point)
// and the ROS 2 parameter file (node: ros__parameters, flat homogeneous arrays) both read back
// exactly, and the YAML written before (with `~` and integer-looking reals) still reads.
#include <gtest/gtest.h>

#include <gaittrust/error.hpp>
#include <gaittrust/io/timing_file.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/text/number_format.hpp>
#include <string>
#include <vector>

#include "../support/input_error_message.hpp"

using namespace gaittrust;
using test_support::input_error_of;

namespace {

std::vector<TrustTable> tables() {
  std::vector<TrustTable> out;
  TrustTable step;
  step.gait = "side wind: \"quoted\"";
  TrustRule rule;
  rule.threshold_deg = 14.0;
  step.rule = rule;
  step.default_trust = 0.0;
  step.intervals = {{1e-06, 0.25, 1.0}, {0.5, 0.75, 0.3}, {0.9, 0.95, 1.0}};
  step.user_keys = {{"x-note", "{\"a\":[1,null,\"b\"]}"}, {"x-by", "\"me\""}};
  out.push_back(step);
  TrustTable speed = step;
  speed.rule = TrustRule{};
  speed.rule->kind = TrustRuleKind::window;
  speed.rule->window = 0.05;
  speed.rule->max_speed_deg_s = 300.0;
  speed.user_keys.clear();
  out.push_back(speed);
  TrustTable empty;
  empty.gait = "none";
  empty.default_trust = 1.0;
  out.push_back(empty);
  TrustTable sampled;
  sampled.kind = TrustKind::sampled;
  sampled.gait = "smooth";
  TrustRule smooth;
  smooth.kind = TrustRuleKind::smooth;
  smooth.full_deg = 10.0;
  smooth.zero_deg = 20.0;
  smooth.samples = 4;
  sampled.rule = smooth;
  sampled.samples = {0.0, 1.0, 0.1 + 0.2, 1e-300};
  out.push_back(sampled);
  return out;
}

}  // namespace

TEST(RosParameterFiles, RealsAlwaysHaveADecimalPoint) {
  EXPECT_EQ(io::format_real(0.0), "0.0");
  EXPECT_EQ(io::format_real(1.0), "1.0");
  EXPECT_EQ(io::format_real(-3.0), "-3.0");
  EXPECT_EQ(io::format_real(0.25), "0.25");
  EXPECT_EQ(io::format_real(1e-06), "1.0e-06");
  EXPECT_EQ(io::format_real(1e20), "1.0e+20");
  EXPECT_EQ(io::format_real(1.5e-300), "1.5e-300");
  EXPECT_EQ(std::stod(io::format_real(0.1 + 0.2)), 0.1 + 0.2);
}

TEST(RosParameterFiles, BothWritersRoundTripExactly) {
  for (const auto& t : tables()) {
    for (auto f : {io::TrustFileFormat::yaml, io::TrustFileFormat::ros2}) {
      const std::string text = io::format_trust(t, f);
      const TrustTable back = io::parse_trust(text, "mem");
      EXPECT_EQ(back, t) << t.gait << "\n" << text;
      EXPECT_EQ(io::format_trust(back, f), text);
    }
    const std::string named = io::format_trust(t, io::TrustFileFormat::ros2, "/robot/gate");
    EXPECT_EQ(named.rfind("/robot/gate:\n  ros__parameters:\n", 0), 0u) << named;
    EXPECT_EQ(io::parse_trust(named, "mem"), t);
  }
}

TEST(RosParameterFiles, Ros1YamlHasNoNullsAndNoIntegerLookingReals) {
  const auto t = tables();
  const std::string text = io::format_trust(t[0], io::TrustFileFormat::yaml);
  EXPECT_EQ(text.find("max_speed_deg_s"), std::string::npos) << text;  // absent = no limit
  EXPECT_NE(text.find("default: 0.0\n"), std::string::npos) << text;
  EXPECT_NE(text.find("threshold_deg: 14.0\n"), std::string::npos) << text;
  EXPECT_NE(text.find("begin: 1.0e-06\n"), std::string::npos) << text;
  EXPECT_NE(text.find("trust: 1.0\n"), std::string::npos) << text;
  EXPECT_NE(text.find("samples: 1000\n"), std::string::npos) << text;  // an integer stays one
  // The user's own null is the user's: kept, as in every other format.
  EXPECT_EQ(text.find("~"), text.find("[1, ~, \"b\"]") + 4) << text;
}

TEST(RosParameterFiles, Ros2FileIsFlat) {
  const auto t = tables();
  const std::string text = io::format_trust(t[1], io::TrustFileFormat::ros2);
  EXPECT_EQ(text.rfind("gaittrust_trust:\n  ros__parameters:\n", 0), 0u) << text;
  EXPECT_NE(text.find("      count: 3\n"), std::string::npos) << text;
  EXPECT_NE(text.find("      begin: [1.0e-06, 0.5, 0.9]\n"), std::string::npos) << text;
  EXPECT_NE(text.find("      value: [1.0, 0.3, 1.0]\n"), std::string::npos) << text;
  EXPECT_EQ(text.find('~'), std::string::npos) << text;
  EXPECT_EQ(text.find("- "), std::string::npos) << text;  // no block lists (of maps)
  // No intervals: no empty arrays, which ROS 2 cannot type.
  const std::string empty = io::format_trust(t[2], io::TrustFileFormat::ros2);
  EXPECT_NE(empty.find("    intervals:\n      count: 0\n"), std::string::npos) << empty;
  EXPECT_EQ(empty.find("[]"), std::string::npos) << empty;
  // User values travel as their JSON text.
  const std::string user = io::format_trust(t[0], io::TrustFileFormat::ros2);
  EXPECT_NE(user.find("x-note: \"{\\\"a\\\":[1,null,\\\"b\\\"]}\""), std::string::npos) << user;
}

TEST(RosParameterFiles, YamlWrittenBeforeStillReads) {
  const std::string old =
      "format: \"gaittrust.trust/1\"\ngait: \"g\"\nsensor: \"head_camera\"\n"
      "kind: \"step\"\nrule:\n  threshold_deg: 14\n  max_speed_deg_s: ~\n"
      "  samples: 1000\ndefault: 0\nintervals:\n  - begin: 0.25\n"
      "    end: 0.5\n    trust: 1\n";
  const TrustTable t = io::parse_trust(old, "old.yaml");
  ASSERT_TRUE(t.rule);
  EXPECT_FALSE(t.rule->max_speed_deg_s);
  EXPECT_EQ(t.rule->threshold_deg, 14.0);
  ASSERT_EQ(t.intervals.size(), 1u);
  EXPECT_EQ(t.intervals[0], (TrustInterval{0.25, 0.5, 1.0}));
}

TEST(RosParameterFiles, Ros2ColumnsThatDisagreeAreErrorsNamingKeyAndLine) {
  const std::string head =
      "n:\n  ros__parameters:\n    format: \"gaittrust.trust/1\"\n"
      "    kind: \"step\"\n    intervals:\n";
  auto message = [&](const std::string& columns) {
    try {
      io::parse_trust(head + columns, "t.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("      count: 2\n      begin: [0.1, 0.5]\n      end: [0.2]\n")
                .find("t.yaml: line 8, key intervals.end: expected an array of 2 values"),
            std::string::npos)
      << message("      count: 2\n      begin: [0.1, 0.5]\n      end: [0.2]\n");
  EXPECT_NE(message("      begin: [0.1]\n      end: [0.2]\n").find("key intervals.count"),
            std::string::npos);
  EXPECT_NE(message("      count: 1\n      end: [0.2]\n").find("key intervals.begin"),
            std::string::npos);
  EXPECT_NE(message("      count: 0\n      trust: [1.0]\n").find("key intervals.trust"),
            std::string::npos);
  EXPECT_NE(message("      count: 1\n      begin: [0.1]\n      end: [\"x\"]\n")
                .find("key intervals[0].end"),
            std::string::npos);
  EXPECT_THROW(io::format_trust(tables()[0], io::TrustFileFormat::ros2, "9lives"), InputError);
  EXPECT_THROW(io::format_trust(tables()[0], io::TrustFileFormat::ros2, "a//b"), InputError);
  // Timing tables go through the same dispatcher: the same node names are refused, with the same
  // message (before, a timing table's writer took any name).
  const TimingTable timing;
  const std::string trust_error = input_error_of(
      [] { io::format_trust(tables()[0], io::TableFileFormat::ros2, "9lives"); });
  EXPECT_EQ(input_error_of([&] { io::format_timing(timing, io::TableFileFormat::ros2, "9lives"); }),
            trust_error);
  EXPECT_NE(trust_error.find("expected a ROS 2 node name"), std::string::npos) << trust_error;
  EXPECT_NO_THROW(io::format_timing(timing, io::TableFileFormat::ros2, "/robot/timing"));
  EXPECT_FALSE(io::valid_ros2_node_name(""));
  EXPECT_FALSE(io::valid_ros2_node_name("a-b"));
  EXPECT_TRUE(io::valid_ros2_node_name("/**"));
  EXPECT_TRUE(io::valid_ros2_node_name("/robot/gate_2"));
}
