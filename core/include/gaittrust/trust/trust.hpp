#pragma once
// Trust rules and trust functions (conventions.md section 6): G(phase) in [0, 1], periodic.
#include <gaittrust/model/curve.hpp>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace gaittrust {

enum class TrustRuleKind { threshold, window, smooth };

struct TrustRule {
  TrustRuleKind kind = TrustRuleKind::threshold;
  double threshold_deg = 0.0;             // threshold: trusted where theta <= threshold
  double window = 0.0;                    // window: width in phase around each minimum
  double full_deg = 0.0;                  // smooth: G = 1 at or below
  double zero_deg = 0.0;                  // smooth: G = 0 at or above
  std::optional<double> max_speed_deg_s;  // any rule: untrusted where faster
  int samples = kDefaultSamples;
  bool operator==(const TrustRule&) const = default;
};

// Throws InputError (source = `source`) if a value is out of range.
void validate(const TrustRule& rule, const std::string& source);

// A half-open phase interval [begin, end); begin > end wraps through 0; [0, 1) is begin 0, end 1.
struct TrustInterval {
  double begin = 0.0;
  double end = 0.0;
  double trust = 1.0;
  double width() const { return end > begin ? end - begin : end - begin + 1.0; }
  bool contains(double phase) const;
  bool operator==(const TrustInterval&) const = default;
};

enum class TrustKind { step, sampled };

struct TrustTable {
  std::string gait;
  std::string sensor = "head_camera";
  TrustKind kind = TrustKind::step;
  std::optional<TrustRule> rule;                 // how it was made (absent for hand-written tables)
  double default_trust = 0.0;                    // step: G outside every interval
  std::vector<TrustInterval> intervals;          // step: sorted by begin, not overlapping
  std::vector<double> samples;                   // sampled: G at phi_i = i / S
  std::map<std::string, std::string> user_keys;  // "x-..." keys, as JSON text

  bool operator==(const TrustTable&) const = default;

  double evaluate(double phase) const;
  // Share of the cycle with G > 0.
  double trusted_fraction() const;
};

// Throws InputError if the table breaks formats.md (ranges, order, overlap).
void validate(const TrustTable& table, const std::string& source);

// The trusted mask of a threshold rule, sample by sample (the sweep uses it without intervals).
std::vector<bool> threshold_mask(const DeviationCurve& curve, double threshold_deg,
                                 std::optional<double> max_speed_deg_s);

// Builds the table of `rule` from `curve` (which must have rule.samples samples).
TrustTable make_trust_table(const DeviationCurve& curve, const TrustRule& rule,
                            const std::string& gait_name);

// Runs of true samples as half-open intervals, merged across phase 1.
std::vector<TrustInterval> runs_to_intervals(const std::vector<bool>& mask);

// Intersection and union of two sets of (trust 1) intervals on the circle.
std::vector<TrustInterval> intersect_intervals(const std::vector<TrustInterval>& a,
                                               const std::vector<TrustInterval>& b);
std::vector<TrustInterval> unite_intervals(const std::vector<TrustInterval>& a);

// Wrap any real phase into [0, 1).
double wrap_phase(double phase);

}  // namespace gaittrust
