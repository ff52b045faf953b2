#include <algorithm>
#include <cmath>
#include <gaittrust/timing/timing.hpp>
#include <numbers>

namespace gaittrust {

DwellWarp::DwellWarp(const TrustTable& trust, double dwell_factor) {
  std::vector<double> knots{0.0, 1.0};
  if (trust.kind == TrustKind::sampled) {
    for (std::size_t i = 1; i < trust.samples.size(); ++i) {
      knots.push_back(static_cast<double>(i) / static_cast<double>(trust.samples.size()));
    }
  } else {
    for (const auto& i : trust.intervals) {
      knots.push_back(wrap_phase(i.begin));
      knots.push_back(wrap_phase(i.end));
    }
  }
  std::sort(knots.begin(), knots.end());
  knots.erase(std::unique(knots.begin(), knots.end()), knots.end());
  const double dwell = std::max(1.0, dwell_factor);
  knot_phase_ = {0.0};
  knot_time_ = {0.0};
  for (std::size_t k = 0; k + 1 < knots.size(); ++k) {
    const double a = knots[k], b = knots[k + 1];
    const bool trusted = trust.evaluate(0.5 * (a + b)) > 0.0;
    const double dt = (b - a) * (trusted ? dwell : 1.0);
    knot_phase_.push_back(b);
    knot_time_.push_back(knot_time_.back() + dt);
    if (trusted) {
      trusted_time_ += dt;
    }
  }
}

double DwellWarp::time_at(double phase) const {
  const double p = wrap_phase(phase);
  const auto it = std::upper_bound(knot_phase_.begin(), knot_phase_.end(), p);
  const auto k = static_cast<std::size_t>(
      std::clamp<long>(it - knot_phase_.begin() - 1, 0, static_cast<long>(knot_phase_.size()) - 2));
  const double a = knot_phase_[k], b = knot_phase_[k + 1];
  return knot_time_[k] + (p - a) / (b - a) * (knot_time_[k + 1] - knot_time_[k]);
}

double DwellWarp::phase_at(double time) const {
  const double cycles = time / cycle();
  const double within = (cycles - std::floor(cycles)) * cycle();
  const auto it = std::upper_bound(knot_time_.begin(), knot_time_.end(), within);
  const auto k = static_cast<std::size_t>(
      std::clamp<long>(it - knot_time_.begin() - 1, 0, static_cast<long>(knot_time_.size()) - 2));
  const double a = knot_time_[k], b = knot_time_[k + 1];
  return wrap_phase(knot_phase_[k] +
                    (within - a) / (b - a) * (knot_phase_[k + 1] - knot_phase_[k]));
}

DwellTiming dwell_timing(const TrustTable& trust, double temporal_freq_rad_s, double dwell_factor,
                         double camera_rate_hz) {
  DwellTiming t;
  const double omega = std::fabs(temporal_freq_rad_s);
  if (omega <= 0.0) {
    return t;  // a static gait has no cycle
  }
  t.nominal_cycle_time_s = 2.0 * std::numbers::pi / omega;
  const DwellWarp warp(trust, dwell_factor);
  t.cycle_time_s = t.nominal_cycle_time_s * warp.cycle();
  t.trusted_time_share = warp.trusted_time() / warp.cycle();
  t.trusted_frames_per_s = camera_rate_hz * t.trusted_time_share;
  return t;
}

}  // namespace gaittrust
