#pragma once
// The trust rule's options as `trust` takes them (--threshold-deg | --window | --smooth, and
// --max-speed-deg-s), shared by every command that builds a rule from flags.
#include <CLI/CLI.hpp>
#include <gaittrust/trust/trust.hpp>
#include <string>
#include <vector>

namespace gaittrust::cli {

struct RuleOptions {
  double threshold_deg = 0.0, window = 0.0, max_speed = 0.0;
  std::vector<double> smooth;
  CLI::Option *threshold = nullptr, *window_option = nullptr, *smooth_option = nullptr,
              *max_speed_option = nullptr;
};
void add_rule_options(CLI::App* cmd, RuleOptions& rule);
// The rule of the options with `samples` (already checked); InputError naming the option (not the
// file key) for a value out of range, or `command` when no rule was given.
TrustRule rule_from_options(const RuleOptions& options, int samples, const std::string& command);

}  // namespace gaittrust::cli
