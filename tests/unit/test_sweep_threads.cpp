// The sweep's worker threads (label `threads`: CI runs these under ThreadSanitizer, in a build of
// this small executable and the workbench tests only, docs/testing.md).
#include <gtest/gtest.h>

#include <gaittrust/model/presets.hpp>
#include <gaittrust/trust/sweep.hpp>

using namespace gaittrust;

// The rows are the same whatever the number of threads, and progress comes in order from one
// thread at a time.
TEST(SweepThreads, FourThreadsGiveTheRowsOfOneInTheSameOrder) {
  const std::vector<SweepAxis> axes = {
      parse_sweep_axis("lateral.amplitude_rad=0.2:0.9:13", "a"),
      parse_sweep_axis("dorsal.spatial_freq_cycles=0.02:0.1:11", "b")};
  SweepOptions one;
  one.threshold_deg = 15;
  one.samples = 64;
  one.threads = 1;
  SweepOptions four = one;
  four.threads = 4;
  long long last_done = -1;
  bool in_order = true;
  four.progress = [&](long long done, long long total) {
    in_order = in_order && done >= last_done && done <= total;
    last_done = done;
  };
  const Gait g = *find_preset(kDefaultPreset);
  const auto a = run_sweep(g, axes, one);
  const auto b = run_sweep(g, axes, four);
  ASSERT_EQ(a.size(), 13u * 11u);
  ASSERT_EQ(b.size(), a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].values, b[i].values) << i;
    EXPECT_EQ(a[i].max_deviation_deg, b[i].max_deviation_deg) << i;
    EXPECT_EQ(a[i].min_deviation_deg, b[i].min_deviation_deg) << i;
    EXPECT_EQ(a[i].trusted_fraction, b[i].trusted_fraction) << i;
  }
  EXPECT_TRUE(in_order);
}
