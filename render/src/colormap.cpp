#include <algorithm>
#include <cmath>
#include <gaittrust/render/colormap.hpp>
#include <numbers>

namespace gaittrust::render {

namespace {

ImU32 rgb(double r, double g, double b, float alpha) {
  auto c = [](double x) { return static_cast<int>(std::lround(255.0 * std::clamp(x, 0.0, 1.0))); };
  return IM_COL32(c(r), c(g), c(b), c(alpha));
}

}  // namespace

ImU32 cyclic_color(double phase, float alpha) {
  // Three cosines 120 degrees apart: equal brightness all round, continuous at 0 = 1.
  const double a = 2.0 * std::numbers::pi * (phase - std::floor(phase));
  auto ch = [&](double shift) { return 0.55 + 0.4 * std::cos(a - shift); };
  return rgb(ch(0.0), ch(2.0 * std::numbers::pi / 3.0), ch(4.0 * std::numbers::pi / 3.0), alpha);
}

ImU32 viridis(double t, float alpha) {
  // Viridis sampled at 9 points (matplotlib's table), linear in between.
  static constexpr double table[9][3] = {
      {0.267, 0.005, 0.329}, {0.283, 0.141, 0.458}, {0.254, 0.265, 0.530},
      {0.207, 0.372, 0.553}, {0.164, 0.471, 0.558}, {0.128, 0.567, 0.551},
      {0.135, 0.659, 0.518}, {0.478, 0.821, 0.318}, {0.993, 0.906, 0.144}};
  const double x = std::clamp(t, 0.0, 1.0) * 8.0;
  const int i = std::min(7, static_cast<int>(x));
  const double f = x - i;
  auto lerp = [&](int k) { return table[i][k] + f * (table[i + 1][k] - table[i][k]); };
  return rgb(lerp(0), lerp(1), lerp(2), alpha);
}

ImU32 trust_color(double g, float alpha) {
  const double t = std::clamp(g, 0.0, 1.0);
  return rgb(0.45 - 0.25 * t, 0.45 + 0.4 * t, 0.45 - 0.15 * t, alpha);
}

}  // namespace gaittrust::render
