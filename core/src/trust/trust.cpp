#include <algorithm>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/model/parameter_registry.hpp>
#include <gaittrust/text/number_format.hpp>
#include <gaittrust/trust/trust.hpp>
#include <string>

namespace gaittrust {

namespace {

void check(bool ok, const std::string& source, const std::string& key, const std::string& what) {
  if (!ok) {
    throw InputError(source, "key " + key, what);
  }
}

// Samples whose angular speed is within the limit (all of them without a
// limit).
std::vector<bool> speed_mask(const DeviationCurve& curve, std::optional<double> max_speed_deg_s) {
  std::vector<bool> mask(static_cast<std::size_t>(curve.samples), true);
  if (!max_speed_deg_s) {
    return mask;
  }
  for (int i = 0; i < curve.samples; ++i) {
    mask[i] = curve.angular_speed_deg_s(i) <= *max_speed_deg_s;
  }
  return mask;
}

}  // namespace

void validate(const TrustRule& rule, const std::string& source) {
  // The ranges are the parameter registry's; a kind's own values count only for
  // that kind.
  for (const ParameterDef& p : rule_parameters()) {
    if ((p.rule_kind && *p.rule_kind != rule.kind) ||
        (p.negative_means_none && !rule.max_speed_deg_s)) {
      continue;
    }
    const double v = p.get(rule);
    check(p.in_valid_range(v), source, std::string(p.key),
          p.expected() + ", got " + io::format_number(v));
  }
  if (rule.kind == TrustRuleKind::smooth) {
    check(rule.zero_deg > rule.full_deg, source, "rule.zero_deg",
          "expected degrees in (full_deg, 180]");
  }
}

double TrustTable::evaluate(double phase) const {
  if (kind == TrustKind::sampled) {
    if (samples.empty()) {
      return 0.0;
    }
    const double x = wrap_phase(phase) * static_cast<double>(samples.size());
    auto i = std::min(static_cast<std::size_t>(x), samples.size() - 1);
    const double f = x - static_cast<double>(i);
    const std::size_t next = (i + 1 == samples.size()) ? 0 : i + 1;
    return (1.0 - f) * samples[i] + f * samples[next];
  }
  // Sorted by begin and not overlapping (validate), so only two intervals can
  // hold the phase: the last that begins at or before it, and the last of all
  // if it wraps through 0. A binary search keeps gating n poses by m intervals
  // at n log m.
  const double p = wrap_phase(phase);
  const auto after =
      std::upper_bound(intervals.begin(), intervals.end(), p,
                       [](double v, const TrustInterval& iv) { return v < iv.begin; });
  if (after != intervals.begin() && std::prev(after)->contains(p)) {
    return std::prev(after)->trust;
  }
  if (!intervals.empty() && intervals.back().contains(p)) {
    return intervals.back().trust;
  }
  return default_trust;
}

double TrustTable::trusted_fraction() const {
  if (kind == TrustKind::sampled) {
    if (samples.empty()) {
      return 0.0;
    }
    // Piecewise linear between samples: the share of each segment where G > 0.
    double covered = 0.0;
    const std::size_t s = samples.size();
    for (std::size_t i = 0; i < s; ++i) {
      const double a = samples[i], b = samples[(i + 1) % s];
      if (a > 0.0 && b > 0.0) {
        covered += 1.0;
      } else if (a > 0.0 || b > 0.0) {
        covered += std::max(a, b) / (a + b);
      }
    }
    return covered / static_cast<double>(s);
  }
  double inside = 0.0, positive = 0.0;
  for (const auto& iv : intervals) {
    inside += iv.width();
    if (iv.trust > 0.0) {
      positive += iv.width();
    }
  }
  return default_trust > 0.0 ? positive + (1.0 - inside) : positive;
}

void validate(const TrustTable& t, const std::string& source) {
  check(std::isfinite(t.default_trust) && t.default_trust >= 0.0 && t.default_trust <= 1.0, source,
        "default", "expected a trust value in [0, 1]");
  if (t.rule) {
    validate(*t.rule, source);
  }
  if (t.kind == TrustKind::sampled) {
    check(t.samples.size() >= 2, source, "samples", "expected at least 2 samples");
    for (std::size_t i = 0; i < t.samples.size(); ++i) {
      check(std::isfinite(t.samples[i]) && t.samples[i] >= 0.0 && t.samples[i] <= 1.0, source,
            "samples[" + std::to_string(i) + "]", "expected a trust value in [0, 1]");
    }
    return;
  }
  for (std::size_t i = 0; i < t.intervals.size(); ++i) {
    const auto& iv = t.intervals[i];
    const std::string key = "intervals[" + std::to_string(i) + "]";
    const bool full = iv.begin == 0.0 && iv.end == 1.0;
    check(std::isfinite(iv.begin) && iv.begin >= 0.0 && iv.begin < 1.0, source, key + ".begin",
          "expected a phase in [0, 1)");
    check(std::isfinite(iv.end) && iv.end >= 0.0 && (iv.end < 1.0 || full), source, key + ".end",
          "expected a phase in [0, 1) (or 1 with begin 0 for the whole cycle)");
    check(iv.begin != iv.end, source, key, "expected begin != end (an empty interval)");
    check(std::isfinite(iv.trust) && iv.trust >= 0.0 && iv.trust <= 1.0, source, key + ".trust",
          "expected a trust value in [0, 1]");
    if (full) {
      check(t.intervals.size() == 1, source, key, "expected [0, 1) to be the only interval");
    }
    if (i > 0) {
      const auto& prev = t.intervals[i - 1];
      check(iv.begin > prev.begin, source, key + ".begin", "expected intervals sorted by begin");
      check(prev.begin < prev.end && iv.begin >= prev.end, source, key,
            "expected intervals not to overlap the one before");
    }
  }
  // Only the last interval may wrap, and it must end before the first begins.
  if (t.intervals.size() > 1) {
    const auto& last = t.intervals.back();
    if (last.begin > last.end) {
      check(last.end <= t.intervals.front().begin, source,
            "intervals[" + std::to_string(t.intervals.size() - 1) + "]",
            "expected the wrapping interval not to overlap the first");
    }
  }
}

std::vector<bool> threshold_mask(const DeviationCurve& curve, double threshold_deg,
                                 std::optional<double> max_speed_deg_s) {
  std::vector<bool> mask = speed_mask(curve, max_speed_deg_s);
  for (int i = 0; i < curve.samples; ++i) {
    mask[i] = mask[i] && curve.deviation_deg[i] <= threshold_deg;
  }
  return mask;
}

TrustTable make_trust_table(const DeviationCurve& curve, const TrustRule& rule,
                            const std::string& gait_name) {
  TrustTable table;
  table.gait = gait_name;
  table.rule = rule;
  switch (rule.kind) {
    case TrustRuleKind::threshold:
      table.intervals =
          runs_to_intervals(threshold_mask(curve, rule.threshold_deg, rule.max_speed_deg_s));
      break;
    case TrustRuleKind::window: {
      std::vector<TrustInterval> windows;
      const auto minima = local_minima(curve);
      if (minima.empty() || rule.window >= 1.0) {
        // A flat curve has no minima: every phase is as good as any other.
        windows.push_back(TrustInterval{0.0, 1.0, 1.0});
      }
      for (const auto& m : minima) {
        if (rule.window >= 1.0) {
          break;
        }
        windows.push_back(TrustInterval{wrap_phase(m.phase - 0.5 * rule.window),
                                        wrap_phase(m.phase + 0.5 * rule.window), 1.0});
      }
      table.intervals = unite_intervals(windows);
      if (rule.max_speed_deg_s) {
        table.intervals = intersect_intervals(
            table.intervals, runs_to_intervals(speed_mask(curve, rule.max_speed_deg_s)));
      }
      break;
    }
    case TrustRuleKind::smooth: {
      table.kind = TrustKind::sampled;
      const auto fast = speed_mask(curve, rule.max_speed_deg_s);
      table.samples.resize(static_cast<std::size_t>(curve.samples));
      for (int i = 0; i < curve.samples; ++i) {
        const double g = (rule.zero_deg - curve.deviation_deg[i]) / (rule.zero_deg - rule.full_deg);
        table.samples[i] = fast[i] ? std::clamp(g, 0.0, 1.0) : 0.0;
      }
      break;
    }
  }
  return table;
}

}  // namespace gaittrust
