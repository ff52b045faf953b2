#pragma once
// Kinect-like sensor imperfections applied to ideal renders: depth noise growing with the square
// of the distance (Nguyen, Izadi and Lovell 2012: sigma_z = 1.2 mm + 1.9 mm (z - 0.4 m)^2 / m^2),
// no depth nearer than 0.4 m or beyond 4 m, and a little colour noise.
#include <random>
#include <vector>

namespace gaittrust::sim {

inline constexpr double kKinectMinDepthM = 0.4;
inline constexpr double kKinectMaxDepthM = 4.0;

double kinect_depth_sigma_m(double depth_m);

void add_depth_noise(std::vector<float>& depth_m, std::mt19937& rng);
void add_color_noise(std::vector<unsigned char>& rgb, double sigma, std::mt19937& rng);

}  // namespace gaittrust::sim
