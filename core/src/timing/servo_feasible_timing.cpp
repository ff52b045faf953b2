#include <algorithm>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/model/robot_chain.hpp>
#include <gaittrust/text/number_format.hpp>
#include <gaittrust/timing/servo_feasible_timing.hpp>

namespace gaittrust {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A base rate search stops here (cycles/s): far above any servo, where only cells no limit
// bounds (no acceleration bound, no joint moving) still gain time.
constexpr double kMaxSearchBase = 1e6;
// The acceleration bound is kept with this relative margin, so that a reader measuring it from the
// table's knot times (rounded sums) still finds it met.
constexpr double kAccelMargin = 1e-6;

// u_k = min_m (u_m + step * d(k, m)) on the cyclic cells: two sweeps each way, twice around.
void lower_envelope(std::vector<double>& u, double step) {
  const std::size_t n = u.size();
  if (!std::isfinite(step)) {
    return;
  }
  if (step == 0.0) {
    std::fill(u.begin(), u.end(), *std::min_element(u.begin(), u.end()));
    return;
  }
  for (std::size_t i = 1; i < 2 * n; ++i) {
    const std::size_t k = i % n;
    u[k] = std::min(u[k], u[(k + n - 1) % n] + step);
  }
  for (std::size_t i = 2 * n - 1; i-- > 0;) {
    const std::size_t k = i % n;
    u[k] = std::min(u[k], u[(k + 1) % n] + step);
  }
}

double sum_time(const std::vector<double>& rates) {
  const double h = 1.0 / static_cast<double>(rates.size());
  double t = 0.0;
  for (double r : rates) {
    t += h / r;  // an unbounded cell takes no time
  }
  return t;
}

}  // namespace

void validate(const ServoLimits& l, const std::string& source) {
  if (!(l.max_joint_speed_rad_s > 0.0)) {
    throw InputError(source, "--max-joint-speed",
                     "expected a joint speed limit > 0 rad/s, got " +
                         io::format_number(l.max_joint_speed_rad_s));
  }
  if (!(l.max_phase_accel_cycles_per_s2 >= 0.0)) {
    throw InputError(source, "--max-phase-accel",
                     "expected a phase acceleration bound >= 0 cycles/s^2, got " +
                         io::format_number(l.max_phase_accel_cycles_per_s2));
  }
}

ServoFeasibleDesigner::ServoFeasibleDesigner(const Gait& gait, const ServoLimits& limits,
                                             const TimingDesigner* head, int cells)
    : limits_(limits), need_(joint_speed_need(gait, std::max(cells, 16))) {
  validate(limits, "timing");
  const int n = need_.cells();
  joint_cap_.assign(n, kInf);
  head_cap_.assign(n, kInf);
  for (int k = 0; k < n; ++k) {
    if (need_.rad_cycle[k] > 0.0) {
      joint_cap_[k] = limits.max_joint_speed_rad_s / need_.rad_cycle[k];
    }
  }
  if (head) {
    head_limit_deg_s_ = head->max_speed_deg_s();
    for (const TimingPiece& p : head->pieces()) {
      if (p.trusted) {
        trusted_pieces_.push_back(p);
      }
      if (!std::isfinite(p.max_rate_cycles_per_s) || !(p.end > p.begin)) {
        continue;
      }
      // Every cell the piece overlaps keeps its limit (conservative where a cell is wider).
      const int first = std::clamp(static_cast<int>(std::floor(p.begin * n)), 0, n - 1);
      const int last = std::clamp(static_cast<int>(std::ceil(p.end * n)) - 1, first, n - 1);
      for (int k = first; k <= last; ++k) {
        head_cap_[k] = std::min(head_cap_[k], p.max_rate_cycles_per_s);
      }
    }
  }
  const double least_s = sum_time(cell_rates(kInf));
  highest_ = least_s > 0.0 ? 1.0 / least_s : kInf;
}

std::vector<double> ServoFeasibleDesigner::cell_rates(double base) const {
  const std::size_t n = joint_cap_.size();
  std::vector<double> u(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double cap = std::min({base, joint_cap_[k], head_cap_[k]});
    u[k] = cap * cap;
  }
  lower_envelope(u, 2.0 * limits_.max_phase_accel_cycles_per_s2 * (1.0 - kAccelMargin) /
                        static_cast<double>(n));
  for (double& v : u) {
    v = std::sqrt(v);
  }
  return u;
}

double ServoFeasibleDesigner::cycle_time_s(double base) const {
  return sum_time(cell_rates(base));
}

ServoTimingBound ServoFeasibleDesigner::tightest_bound(ServoTimingBound::Kind kind) const {
  const bool joint = kind == ServoTimingBound::Kind::joint_speed;
  const std::vector<double>& cap = joint ? joint_cap_ : head_cap_;
  ServoTimingBound b;
  const auto lowest = std::min_element(cap.begin(), cap.end());
  if (!std::isfinite(*lowest)) {
    return b;
  }
  const auto k = static_cast<std::size_t>(lowest - cap.begin());
  b.kind = kind;
  b.phase = (static_cast<double>(k) + 0.5) / static_cast<double>(cap.size());
  b.rate_cycles_per_s = *lowest;
  b.joint = joint ? need_.joint[k] : 0;
  b.joint_rate_rad_cycle = joint ? need_.rad_cycle[k] : 0.0;
  return b;
}

TimingTable ServoFeasibleDesigner::table_of(const std::vector<double>& rates, double base,
                                            const std::string& gait,
                                            const std::string& sensor) const {
  const int n = static_cast<int>(rates.size());
  TimingTable t;
  t.gait = gait;
  t.sensor = sensor;
  t.base_cycles_per_s = base;
  t.max_speed_deg_s = head_limit_deg_s_;
  t.knot_phase = {0.0};
  t.knot_time_s = {0.0};
  for (int k = 0; k < n;) {
    int e = k + 1;
    while (e < n && rates[e] == rates[k]) {
      ++e;
    }
    const double width = static_cast<double>(e - k) / n;
    t.knot_phase.push_back(e == n ? 1.0 : static_cast<double>(e) / n);
    t.knot_time_s.push_back(t.knot_time_s.back() + width / rates[k]);
    k = e;
  }
  t.cycle_time_s = t.knot_time_s.back();
  // The time where G > 0: each trusted piece's overlap with each cell, at the cell's rate.
  double trusted_s = 0.0;
  for (const TimingPiece& p : trusted_pieces_) {
    const int first = std::clamp(static_cast<int>(std::floor(p.begin * n)), 0, n - 1);
    const int last = std::clamp(static_cast<int>(std::ceil(p.end * n)) - 1, first, n - 1);
    for (int k = first; k <= last; ++k) {
      const double lo = std::max(p.begin, static_cast<double>(k) / n);
      const double hi = std::min(p.end, static_cast<double>(k + 1) / n);
      trusted_s += std::max(0.0, hi - lo) / rates[k];
    }
  }
  t.trusted_time_share = std::clamp(trusted_s / t.cycle_time_s, 0.0, 1.0);
  return t;
}

TimingTable ServoFeasibleDesigner::design_base(double base, const std::string& gait,
                                               const std::string& sensor) const {
  if (!(std::isfinite(base) && base > 0.0)) {
    throw InputError("timing", "base rate",
                     "expected a finite number of cycles/s > 0, got " + io::format_number(base));
  }
  return table_of(cell_rates(base), base, gait, sensor);
}

std::optional<TimingTable> ServoFeasibleDesigner::design_average(double average,
                                                                 const std::string& gait,
                                                                 const std::string& sensor) const {
  if (!(std::isfinite(average) && average > 0.0)) {
    throw InputError("timing", "average rate",
                     "expected a finite number of cycles/s > 0, got " + io::format_number(average));
  }
  // The highest itself is feasible: allow for its rounding to and from decimal.
  if (average > highest_ * (1.0 + 1e-12)) {
    return std::nullopt;
  }
  const double target_s = 1.0 / average;
  // T(C) falls as C grows; lo = the average rate itself is never too fast (every cell <= C).
  double lo = average;
  double hi = average;
  while (cycle_time_s(hi) > target_s && hi < kMaxSearchBase) {
    lo = hi;
    hi = std::min(2.0 * hi, kMaxSearchBase);
  }
  for (int i = 0; i < 200 && hi > lo * (1.0 + 1e-15); ++i) {
    const double mid = std::sqrt(lo * hi);
    (cycle_time_s(mid) > target_s ? lo : hi) = mid;
  }
  std::vector<double> rates = cell_rates(hi);
  // Scale down to the exact cycle: c <= 1 keeps every cap and the acceleration bound.
  const double c = std::min(1.0, sum_time(rates) * average);
  for (double& r : rates) {
    r *= c;
  }
  return table_of(rates, hi * c, gait, sensor);
}

double robot_joint_speed_limit_rad_s(const DeviationCurve& curve) {
  if (curve.robot && std::isfinite(curve.robot->max_joint_speed_rad_s())) {
    return curve.robot->max_joint_speed_rad_s();
  }
  if (curve.gait && curve.gait->robot.max_joint_speed_rad_s > 0.0) {
    return curve.gait->robot.max_joint_speed_rad_s;
  }
  return kInf;
}

double highest_servo_feasible_rate(const Gait& gait, const ServoLimits& limits) {
  return ServoFeasibleDesigner(gait, limits).highest_average_rate();
}

}  // namespace gaittrust
