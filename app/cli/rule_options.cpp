#include "cli/rule_options.hpp"

#include <gaittrust/error.hpp>
#include <map>

namespace gaittrust::cli {

void add_rule_options(CLI::App* cmd, RuleOptions& r) {
  r.threshold = cmd->add_option("--threshold-deg", r.threshold_deg,
                                "Step: trusted where the deviation is at most T degrees");
  r.window_option = cmd->add_option(
      "--window", r.window, "Step: an interval of this phase width around each deviation minimum");
  r.smooth_option =
      cmd->add_option("--smooth", r.smooth,
                      "Sampled: G = 1 at or below FULL_DEG, 0 at or above ZERO_DEG, linear between")
          ->expected(2);
  r.threshold->excludes(r.window_option)->excludes(r.smooth_option);
  r.window_option->excludes(r.smooth_option);
  r.max_speed_option =
      cmd->add_option("--max-speed-deg-s", r.max_speed,
                      "Also untrusted where the head turns faster than this (deg/s)");
}

TrustRule rule_from_options(const RuleOptions& o, int samples, const std::string& command) {
  TrustRule rule;
  if (o.threshold->count()) {
    rule.kind = TrustRuleKind::threshold;
    rule.threshold_deg = o.threshold_deg;
  } else if (o.window_option->count()) {
    rule.kind = TrustRuleKind::window;
    rule.window = o.window;
  } else if (o.smooth_option->count()) {
    rule.kind = TrustRuleKind::smooth;
    rule.full_deg = o.smooth[0];
    rule.zero_deg = o.smooth[1];
  } else {
    throw InputError(command, "", "expected one of --threshold-deg, --window or --smooth");
  }
  if (o.max_speed_option->count()) {
    rule.max_speed_deg_s = o.max_speed;
  }
  rule.samples = samples;
  try {
    validate(rule, command);
  } catch (const InputError& e) {
    // Name the option, not the file key: "rule.threshold_deg" came from --threshold-deg.
    static const std::map<std::string, std::string> option_of = {
        {"key rule.threshold_deg", "--threshold-deg"},
        {"key rule.window", "--window"},
        {"key rule.full_deg", "--smooth"},
        {"key rule.zero_deg", "--smooth"},
        {"key rule.max_speed_deg_s", "--max-speed-deg-s"}};
    const auto it = option_of.find(e.where());
    throw InputError(it != option_of.end() ? it->second : command, "", e.expected());
  }
  return rule;
}

}  // namespace gaittrust::cli
