#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/text/number_format.hpp>
#include <gaittrust/timing/timing_lookup.hpp>
#include <gaittrust/timing/timing_table.hpp>

namespace gaittrust {

double TimingTable::time_at(double phase) const {
  return timing_lookup::time_at(knot_phase.data(), knot_time_s.data(), knot_phase.size(), phase);
}

double TimingTable::phase_at(double time_s) const {
  return timing_lookup::phase_at(knot_phase.data(), knot_time_s.data(), knot_phase.size(), time_s);
}

double TimingTable::rate_cycles_per_s(double phase) const {
  double p = phase - std::floor(phase);
  if (p >= 1.0) {
    p = 0.0;
  }
  const std::size_t k = timing_lookup::segment(knot_phase.data(), knot_phase.size(), p);
  return (knot_phase[k + 1] - knot_phase[k]) / (knot_time_s[k + 1] - knot_time_s[k]);
}

void validate(const TimingTable& t, const std::string& source) {
  auto positive = [&](const char* key, double v) {
    if (!(std::isfinite(v) && v > 0.0)) {
      throw InputError(source, std::string("key ") + key,
                       "expected a finite number > 0, got " + io::format_number(v));
    }
  };
  positive("base_cycles_per_s", t.base_cycles_per_s);
  positive("max_speed_deg_s", t.max_speed_deg_s);
  positive("cycle_time_s", t.cycle_time_s);
  if (!(t.trusted_time_share >= 0.0 && t.trusted_time_share <= 1.0)) {
    throw InputError(source, "key trusted_time_share",
                     "expected a number in [0, 1], got " + io::format_number(t.trusted_time_share));
  }
  if (t.knot_phase.size() != t.knot_time_s.size()) {
    throw InputError(source, "key knots", "expected as many phases as times");
  }
  const std::size_t n = t.knot_phase.size();
  if (n < 2) {
    throw InputError(source, "key knots",
                     "expected at least two knots (phase 0 and phase 1), got " + std::to_string(n));
  }
  auto knot = [](std::size_t k, const char* field) {
    return "key knots[" + std::to_string(k) + "]." + field;
  };
  if (t.knot_phase[0] != 0.0 || t.knot_time_s[0] != 0.0) {
    throw InputError(source, t.knot_phase[0] != 0.0 ? knot(0, "phase") : knot(0, "time_s"),
                     "expected the first knot at phase 0, time 0");
  }
  for (std::size_t k = 1; k < n; ++k) {
    if (!(t.knot_phase[k] > t.knot_phase[k - 1] && t.knot_phase[k] <= 1.0)) {
      throw InputError(source, knot(k, "phase"),
                       "expected a phase above the previous knot's " +
                           io::format_number(t.knot_phase[k - 1]) + " and at most 1, got " +
                           io::format_number(t.knot_phase[k]));
    }
    if (!(std::isfinite(t.knot_time_s[k]) && t.knot_time_s[k] > t.knot_time_s[k - 1])) {
      throw InputError(source, knot(k, "time_s"),
                       "expected a time above the previous knot's " +
                           io::format_number(t.knot_time_s[k - 1]) + ", got " +
                           io::format_number(t.knot_time_s[k]));
    }
  }
  if (t.knot_phase[n - 1] != 1.0) {
    throw InputError(
        source, knot(n - 1, "phase"),
        "expected the last knot at phase 1, got " + io::format_number(t.knot_phase[n - 1]));
  }
  if (t.knot_time_s[n - 1] != t.cycle_time_s) {
    throw InputError(source, knot(n - 1, "time_s"),
                     "expected the last knot at cycle_time_s " + io::format_number(t.cycle_time_s) +
                         ", got " + io::format_number(t.knot_time_s[n - 1]));
  }
}

}  // namespace gaittrust
