#include "sim/kinect_noise.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace gaittrust::sim {

double kinect_depth_sigma_m(double z) {
  return 0.0012 + 0.0019 * (z - 0.4) * (z - 0.4);
}

namespace {

// Normal samples drawn from a table of 2^16 standard normals at positions from a fast 64-bit
// generator: a million samples a frame at a tenth of std::normal_distribution's cost. The table is
// made once per process from a fixed seed (12345), so it is the same for every run; the run's seed
// picks the positions (the fast generator starts from two draws of the run's generator), so the
// samples are still reproducible from the seed.
class FastNormal {
 public:
  explicit FastNormal(std::mt19937& rng)
      : state_(rng() | (static_cast<std::uint64_t>(rng()) << 32)) {
    static const std::vector<float> table = [] {
      std::mt19937 g(12345);
      std::normal_distribution<float> n(0.0f, 1.0f);
      std::vector<float> t(1 << 16);
      for (float& v : t) {
        v = n(g);
      }
      return t;
    }();
    table_ = &table;
  }
  float operator()() {
    state_ ^= state_ << 13;
    state_ ^= state_ >> 7;
    state_ ^= state_ << 17;
    return (*table_)[static_cast<std::size_t>(state_ >> 48)];
  }

 private:
  std::uint64_t state_;
  const std::vector<float>* table_;
};

}  // namespace

void add_depth_noise(std::vector<float>& depth, std::mt19937& rng) {
  FastNormal n(rng);
  for (float& d : depth) {
    if (d < kKinectMinDepthM || d > kKinectMaxDepthM) {
      d = 0.0f;
      continue;
    }
    d = static_cast<float>(d + kinect_depth_sigma_m(d) * n());
  }
}

void add_color_noise(std::vector<unsigned char>& rgb, double sigma, std::mt19937& rng) {
  FastNormal n(rng);
  const auto s = static_cast<float>(sigma);
  for (unsigned char& c : rgb) {
    c = static_cast<unsigned char>(std::clamp(c + s * n() + 0.5f, 0.0f, 255.0f));
  }
}

}  // namespace gaittrust::sim
