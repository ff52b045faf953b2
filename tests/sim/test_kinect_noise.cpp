// The Kinect noise model against its formula (Nguyen, Izadi and Lovell 2012), by statistics of
// many samples, and its range limits and reproducibility.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "sim/kinect_noise.hpp"

using namespace gaittrust::sim;

namespace {

struct Moments {
  double mean = 0, sd = 0;
};

template <class T>
Moments moments(const std::vector<T>& v) {
  Moments m;
  for (T x : v) m.mean += x;
  m.mean /= static_cast<double>(v.size());
  for (T x : v) m.sd += (x - m.mean) * (x - m.mean);
  m.sd = std::sqrt(m.sd / static_cast<double>(v.size() - 1));
  return m;
}

}  // namespace

TEST(KinectNoise, SigmaIsTheFormula) {
  EXPECT_DOUBLE_EQ(kinect_depth_sigma_m(0.4), 0.0012);
  EXPECT_NEAR(kinect_depth_sigma_m(1.4), 0.0012 + 0.0019, 1e-15);
  EXPECT_NEAR(kinect_depth_sigma_m(3.4), 0.0012 + 0.0019 * 9.0, 1e-15);
}

TEST(KinectNoise, DepthSamplesHaveTheFormulasSpreadAroundTheTrueDepth) {
  // 2^18 pixels a depth: the sample mean within 4 standard errors, the spread within 2 %.
  for (double z : {0.5, 1.5, 3.0, 3.9}) {
    std::vector<float> d(1 << 18, static_cast<float>(z));
    std::mt19937 rng(3);
    add_depth_noise(d, rng);
    const Moments m = moments(d);
    const double sigma = kinect_depth_sigma_m(z);
    EXPECT_NEAR(m.mean, z, 4.0 * sigma / std::sqrt(static_cast<double>(d.size())) + 1e-6) << z;
    EXPECT_NEAR(m.sd / sigma, 1.0, 0.02) << z;
  }
}

TEST(KinectNoise, NoDepthOutsideTheSensorsRange) {
  std::vector<float> d{0.0f, 0.39f, 0.41f, 3.99f, 4.01f, 10.0f};
  std::mt19937 rng(1);
  add_depth_noise(d, rng);
  EXPECT_EQ(d[0], 0.0f);
  EXPECT_EQ(d[1], 0.0f);
  EXPECT_GT(d[2], 0.0f);
  EXPECT_GT(d[3], 0.0f);
  EXPECT_EQ(d[4], 0.0f);
  EXPECT_EQ(d[5], 0.0f);
}

TEST(KinectNoise, TheSeedDecidesTheSamples) {
  auto noisy = [](unsigned seed) {
    std::vector<float> d(1000, 2.0f);
    std::mt19937 rng(seed);
    add_depth_noise(d, rng);
    return d;
  };
  EXPECT_EQ(noisy(7), noisy(7));
  EXPECT_NE(noisy(7), noisy(8));
  // Consecutive frames of one run draw different noise.
  std::mt19937 rng(7);
  std::vector<float> a(1000, 2.0f), b(1000, 2.0f);
  add_depth_noise(a, rng);
  add_depth_noise(b, rng);
  EXPECT_NE(a, b);
}

TEST(KinectNoise, ColourNoiseHasItsSigmaAndStaysInRange) {
  std::vector<unsigned char> rgb(1 << 18, 128);
  std::mt19937 rng(5);
  add_color_noise(rgb, 2.0, rng);
  const Moments m = moments(rgb);
  EXPECT_NEAR(m.mean, 128.0, 0.05);
  // Rounding to whole levels adds a variance of 1/12.
  EXPECT_NEAR(m.sd, std::sqrt(4.0 + 1.0 / 12.0), 0.05);
  std::vector<unsigned char> edges(1000, 0);
  edges.resize(2000, 255);
  add_color_noise(edges, 20.0, rng);
  for (std::size_t i = 0; i < edges.size(); ++i) {
    EXPECT_TRUE(i < 1000 ? edges[i] < 100 : edges[i] > 155) << i;  // clamped, not wrapped
  }
}
