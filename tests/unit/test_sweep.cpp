// The sweep's own checks: each key once, every value checked before any work starts.
#include <gtest/gtest.h>

#include <gaittrust/error.hpp>
#include <gaittrust/presets.hpp>
#include <gaittrust/sweep.hpp>

using namespace gaittrust;

TEST(Sweep, AKeyGivenTwiceIsAnError) {
  const Gait g = *find_preset(kDefaultPreset);
  SweepOptions options;
  options.threshold_deg = 10.0;
  options.samples = 50;
  const auto a = parse_sweep_axis("lateral.amplitude_rad=0.2:0.4:2", "--vary");
  const auto b = parse_sweep_axis("robot.joints=8:10:2", "--vary");
  EXPECT_EQ(run_sweep(g, {a, b}, options).size(), 4u);
  try {
    run_sweep(g, {a, b, a}, options);
    FAIL() << "the same key twice was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "--vary lateral.amplitude_rad");
    EXPECT_NE(e.expected().find("once"), std::string::npos) << e.what();
  }
}

TEST(Sweep, AxisKeysAreTheRegistrysGaitKeys) {
  EXPECT_NO_THROW(parse_sweep_axis("dorsal.spatial_freq_cycles=0:0.1:3", "--vary"));
  EXPECT_THROW(parse_sweep_axis("rule.threshold_deg=0:10:3", "--vary"), InputError);
  EXPECT_THROW(parse_sweep_axis("lateral.amplitude=0:1:3", "--vary"), InputError);
  EXPECT_THROW(parse_sweep_axis("robot.joints=2:4:0", "--vary"), InputError);
  EXPECT_THROW(parse_sweep_axis("robot.joints=2:4:1x", "--vary"), InputError);
  EXPECT_THROW(parse_sweep_axis("robot.joints=2:nan:3", "--vary"), InputError);
}

TEST(Sweep, MoreCombinationsThanMemoryHoldsHonestlyIsAnErrorBeforeAnyWork) {
  // 10 000 x 1 001 is just over the limit: refused at once (it was accepted, and at the old
  // limit of 10^8 rows the sweep ended in bad_alloc).
  const std::vector<SweepAxis> axes = {parse_sweep_axis("lateral.amplitude_rad=0.1:0.6:10000", "a"),
                                       parse_sweep_axis("dorsal.amplitude_rad=0.1:0.6:1001", "b")};
  SweepOptions options;
  options.threshold_deg = 10;
  options.samples = 3;
  options.threads = 1;
  try {
    run_sweep(*find_preset(kDefaultPreset), axes, options);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("at most 10000000 combinations"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(parse_sweep_axis("lateral.amplitude_rad=0.1:0.6:10000001", "c"), InputError);
}
