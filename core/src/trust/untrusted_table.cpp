#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gaittrust/text/number_format.hpp>
#include <gaittrust/trust/untrusted_table.hpp>
#include <limits>
#include <string>

namespace gaittrust {

namespace {

bool trusts_some(const TrustTable& table) {
  return table.trusted_fraction() > 0.0;
}

std::string two_decimals(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%.2f", v);
  return text;
}

// The least value k / per_unit (k an integer) at or above `from` for which `make(value)` trusts
// some, or NaN when none does within a thousand steps (k / per_unit prints as typed: 14.02).
template <class Make>
double least_trusting(double from, double per_unit, const Make& make) {
  const double k0 = std::ceil(from * per_unit);
  for (int i = 0; i < 1000; ++i) {
    const double v = (k0 + i) / per_unit;
    if (v >= from && trusts_some(make(v))) {
      return v;
    }
  }
  return std::nan("");
}

}  // namespace

std::string explain_untrusted_table(const DeviationCurve& curve, const TrustRule& rule,
                                    const TrustTable& table) {
  if (trusts_some(table) || curve.samples <= 0) {
    return "";
  }
  TrustRule without_speed = rule;
  without_speed.max_speed_deg_s.reset();
  const TrustTable by_deviation = make_trust_table(curve, without_speed, "");
  const double least = curve.min_deviation_deg();
  const std::string head = "trusts no phase: ";
  if (!trusts_some(by_deviation) && rule.kind == TrustRuleKind::threshold) {
    const double t = least_trusting(least, 100.0, [&](double v) {
      TrustRule r = rule;
      r.threshold_deg = v;
      return make_trust_table(curve, r, "");
    });
    return head + "the least deviation is " + two_decimals(least) +
           " deg, above the threshold of " + io::format_number(rule.threshold_deg) + " deg" +
           (std::isnan(t) ? std::string()
                          : "; a threshold of " + io::format_number(t) + " deg trusts some");
  }
  if (!trusts_some(by_deviation) && rule.kind == TrustRuleKind::smooth) {
    const double z = least_trusting(std::max(least, rule.full_deg) + 1e-9, 100.0, [&](double v) {
      TrustRule r = rule;
      r.zero_deg = v;
      return make_trust_table(curve, r, "");
    });
    return head + "the least deviation is " + two_decimals(least) +
           " deg, at or above the zero of " + io::format_number(rule.zero_deg) + " deg" +
           (std::isnan(z) ? std::string()
                          : "; a zero of " + io::format_number(z) + " deg trusts some");
  }
  if (!rule.max_speed_deg_s) {
    return head + "the rule trusts no sample";
  }
  // The speed limit removes every phase the deviation rule trusts.
  double slowest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < curve.samples; ++i) {
    if (by_deviation.evaluate(curve.phase(i)) > 0.0) {
      slowest = std::min(slowest, curve.angular_speed_deg_s(i));
    }
  }
  const double v = std::isfinite(slowest) ? least_trusting(slowest, 10.0,
                                                           [&](double s) {
                                                             TrustRule r = rule;
                                                             r.max_speed_deg_s = s;
                                                             return make_trust_table(curve, r, "");
                                                           })
                                          : std::nan("");
  return head + "every phase the deviation rule trusts turns faster than the max speed of " +
         io::format_number(*rule.max_speed_deg_s) + " deg/s" +
         (std::isnan(v) ? std::string()
                        : " (the slowest at " + two_decimals(slowest) + " deg/s); a max speed of " +
                              io::format_number(v) + " deg/s trusts some");
}

}  // namespace gaittrust
