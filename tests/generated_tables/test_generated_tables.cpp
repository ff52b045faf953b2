// The emitted C++ tables give exactly the library's G(phase) for the same gait and rule.
#include <gtest/gtest.h>

#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/model/curve.hpp>
#include <gaittrust/trust/trust.hpp>

#include "sidewind_step.hpp"

double cxx11_sidewind(double phase);
double cxx11_slither(double phase);
double cxx11_empty(double phase);

using namespace gaittrust;

namespace {
Gait asset(const std::string& name) {
  return io::read_gait_file(GAITTRUST_SOURCE_DIR "/assets/gaits/" + name + ".gait.json");
}
}  // namespace

TEST(GeneratedTables, StepTableMatchesLibrary) {
  TrustRule rule;
  rule.threshold_deg = 14.36;
  const TrustTable t = make_trust_table(compute_curve(asset("sidewind"), 1000), rule, "sidewind");
  ASSERT_EQ(gaittrust_tables::sidewind_head_camera::kIntervalCount, t.intervals.size());
  for (int k = -3000; k < 6000; ++k) {
    const double phase = k * 0.000377;
    EXPECT_EQ(cxx11_sidewind(phase), t.evaluate(phase)) << phase;
  }
  EXPECT_EQ(cxx11_sidewind(0.345), 1.0);
  EXPECT_EQ(cxx11_sidewind(0.5), 0.0);
}

TEST(GeneratedTables, SampledTableMatchesLibrary) {
  TrustRule rule;
  rule.kind = TrustRuleKind::smooth;
  rule.full_deg = 2;
  rule.zero_deg = 8;
  rule.max_speed_deg_s = 400;
  const TrustTable t = make_trust_table(compute_curve(asset("slither"), 1000), rule, "slither");
  for (int k = -3000; k < 6000; ++k) {
    const double phase = k * 0.000377;
    EXPECT_NEAR(cxx11_slither(phase), t.evaluate(phase), 1e-15) << phase;
  }
}

TEST(GeneratedTables, EmptyTableGivesTheDefault) {
  for (int k = 0; k < 1000; ++k) EXPECT_EQ(cxx11_empty(k / 1000.0), 0.0);
}
