// Frame scheduling of the simulated camera: how many frames, when, and the sub-frames each
// exposure averages.
#include <gtest/gtest.h>

#include "sim/frame_schedule.hpp"

using gaittrust::sim::FrameSchedule;

TEST(FrameSchedule, FramesFromTimeZeroForTheDuration) {
  EXPECT_EQ(FrameSchedule(20.0, 30.0, 0.0, 1).frames(), 600);  // 20 * 30 despite rounding
  EXPECT_EQ(FrameSchedule(2.0, 15.0, 0.0, 1).frames(), 30);
  EXPECT_EQ(FrameSchedule(0.1, 30.0, 0.0, 1).frames(), 3);
  EXPECT_EQ(FrameSchedule(0.99, 10.0, 0.0, 1).frames(), 9);
  const FrameSchedule s(1.0, 30.0, 0.0, 1);
  EXPECT_EQ(s.frame_time_s(0), 0.0);
  EXPECT_DOUBLE_EQ(s.frame_time_s(29), 29.0 / 30.0);
}

TEST(FrameSchedule, SubframesSpanTheExposureCentredOnTheFrame) {
  const double exposure = 1.0 / 60.0;
  const FrameSchedule s(2.0, 15.0, exposure, 5);
  ASSERT_EQ(s.subframes(), 5);
  ASSERT_EQ(s.depth_subframe(), 2);
  for (long long f : {0LL, 7LL, 29LL}) {
    const double t = s.frame_time_s(f);
    double sum = 0.0;
    for (int j = 0; j < 5; ++j) {
      sum += s.subframe_time_s(f, j);
      if (j > 0) {  // evenly spaced, at the middles of five equal slices of the exposure
        EXPECT_NEAR(s.subframe_time_s(f, j) - s.subframe_time_s(f, j - 1), exposure / 5, 1e-15);
      }
    }
    EXPECT_NEAR(sum / 5, t, 1e-15);
    EXPECT_NEAR(s.subframe_time_s(f, 0), t - 0.4 * exposure, 1e-15);
    EXPECT_EQ(s.subframe_time_s(f, s.depth_subframe()), t);  // the depth is the frame's time
  }
}

TEST(FrameSchedule, OneSubframeIsTheFrameItself) {
  for (int n : {1, 0, -3}) {
    const FrameSchedule s(1.0, 30.0, 0.5, n);
    EXPECT_EQ(s.subframes(), 1);
    EXPECT_EQ(s.depth_subframe(), 0);
    EXPECT_EQ(s.subframe_time_s(4, 0), s.frame_time_s(4));
  }
}
