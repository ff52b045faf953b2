// `summary [--gait F | --preset NAME] [--window W]`: the gait's deviation summary, a text plot and
// its trust table in the terminal, for a look at a gait without opening the workbench.
#include <cstdio>
#include <gaittrust/error.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/model/chain_curve.hpp>
#include <gaittrust/model/curve.hpp>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/trust/trust.hpp>
#include <memory>

#include "cli/ascii_plot.hpp"
#include "cli/common.hpp"

namespace gaittrust::cli {

void add_summary_command(CLI::App& app) {
  struct Options {
    GaitArgument gait;
    double window = 0.01;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd =
      app.add_subcommand("summary", "Deviation summary, text plot and trust table of a gait");
  add_gait_argument(cmd, opt->gait);
  opt->gait.preset_option->description("Or: a shipped gait by name (default " +
                                       std::string(kDefaultPreset) + ")");
  cmd->add_option("--window", opt->window,
                  "Trusted window width around each minimum (default 0.01)");
  cmd->callback([opt] {
    const Gait gait = opt->gait.given() ? opt->gait.load() : *find_preset(kDefaultPreset);
    TrustRule rule;
    rule.kind = TrustRuleKind::window;
    rule.window = opt->window;
    validate(rule, "--window");
    const std::shared_ptr<const RobotChain> robot = opt->gait.robot(gait);
    const DeviationCurve curve = compute_curve(gait, robot, rule.samples);
    const TrustTable table = make_trust_table(curve, rule, gait.name);
    std::string out;
    char line[256];
    std::snprintf(line, sizeof line, "gait %s: %d joints, %s\n", gait.name.c_str(),
                  gait.robot.joints, gait.description.c_str());
    out += line;
    if (robot) {
      out += "robot: " + robot->name + "\n";
    }
    std::snprintf(line, sizeof line,
                  "head deviation over one cycle (S = %d): max %.2f deg, min %.2f deg\n",
                  curve.samples, curve.max_deviation_deg(), curve.min_deviation_deg());
    out += line;
    for (const auto& m : local_minima(curve)) {
      std::snprintf(line, sizeof line, "  minimum at phase %.4f: %.2f deg\n", m.phase,
                    m.deviation_deg);
      out += line;
    }
    out += "\n" + ascii_plot(curve, table) + "\n";
    std::snprintf(line, sizeof line,
                  "trust table (window %.3g around each minimum, %.1f%% of the cycle):\n",
                  rule.window, 100.0 * table.trusted_fraction());
    out += line;
    out += io::format_trust(table, io::TrustFileFormat::json);
    write_output("-", out);
  });
}

}  // namespace gaittrust::cli
