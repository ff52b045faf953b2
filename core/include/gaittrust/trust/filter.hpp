#pragma once
// How filters use G (the paper's eqs. 3 and 4): an information filter multiplies the sensor's
// information by G, a Kalman filter divides its measurement covariance by G, and G = 0 drops the
// measurement. See docs/conventions.md for a worked example.
#include <optional>
#include <stdexcept>
#include <type_traits>

namespace gaittrust {

namespace detail {
// An Eigen expression (R.inverse(), A * B, ...) as the matrix it computes, so the result owns its
// numbers (an expression would refer to a temporary argument); anything else as it is.
template <class T>
auto plain_value(const T& v, int) -> std::decay_t<decltype(v.eval())> {
  return v.eval();
}
template <class T>
T plain_value(const T& v, long) {
  return v;
}
template <class T>
using plain_t = decltype(plain_value(std::declval<const T&>(), 0));
}  // namespace detail

inline void check_trust(double g) {
  if (!(g >= 0.0 && g <= 1.0)) throw std::invalid_argument("trust must be in [0, 1]");
}

// Eq. 3: I(phi) = I * G(phi). Works for a scalar, an Eigen matrix or any Eigen expression
// (scale_information(R.inverse(), g) is a matrix).
template <class Information>
auto scale_information(const Information& information, double g)
    -> detail::plain_t<decltype(information * g)> {
  check_trust(g);
  return detail::plain_value(information * g, 0);
}

// Eq. 4: R(phi) = R / G(phi); no value when G = 0 (infinite covariance: drop the measurement).
template <class Covariance>
auto scale_covariance(const Covariance& covariance, double g)
    -> std::optional<detail::plain_t<decltype(covariance / g)>> {
  check_trust(g);
  if (g == 0.0) return std::nullopt;
  return detail::plain_value(covariance / g, 0);
}

// A SLAM front end keeps a frame only where G > 0.
inline bool keep_measurement(double g) {
  check_trust(g);
  return g > 0.0;
}

}  // namespace gaittrust
