#pragma once
// How filters use G (the paper's eqs. 3 and 4): an information filter multiplies the sensor's
// information by G, a Kalman filter divides its measurement covariance by G, and G = 0 drops the
// measurement. See docs/conventions.md for a worked example.
#include <optional>
#include <stdexcept>

namespace gaittrust {

inline void check_trust(double g) {
  if (!(g >= 0.0 && g <= 1.0)) throw std::invalid_argument("trust must be in [0, 1]");
}

// Eq. 3: I(phi) = I * G(phi). Works for a scalar or an Eigen matrix.
template <class Information>
Information scale_information(const Information& information, double g) {
  check_trust(g);
  return information * g;
}

// Eq. 4: R(phi) = R / G(phi); no value when G = 0 (infinite covariance: drop the measurement).
template <class Covariance>
std::optional<Covariance> scale_covariance(const Covariance& covariance, double g) {
  check_trust(g);
  if (g == 0.0) return std::nullopt;
  return Covariance(covariance / g);
}

// A SLAM front end keeps a frame only where G > 0.
inline bool keep_measurement(double g) {
  check_trust(g);
  return g > 0.0;
}

}  // namespace gaittrust
