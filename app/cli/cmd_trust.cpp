// `trust (--gait F | --curve F.csv) (--threshold-deg T | --window W | --smooth FULL ZERO)
// [--max-speed-deg-s V]
//  [--samples S] [--format json|csv|yaml|ros2|cpp] [--ros2-node NAME] [--out F]`.
#include <cstdio>
#include <gaittrust/error.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/model/curve.hpp>
#include <gaittrust/trust/trust.hpp>
#include <gaittrust/trust/untrusted_table.hpp>
#include <memory>

#include "cli/common.hpp"
#include "cli/curve_source.hpp"
#include "cli/rule_options.hpp"

namespace gaittrust::cli {

void add_trust_command(CLI::App& app) {
  struct Options {
    GaitArgument gait;
    std::string curve, out, format, ros2_node = std::string(io::kDefaultRos2Node);
    RuleOptions rule;
    long long samples = kDefaultSamples;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("trust", "Trust table of a gait under a rule");
  add_gait_argument(cmd, opt->gait);
  auto* cf = cmd->add_option("--curve", opt->curve,
                             "Or: a curve CSV (gaittrust curve, of a gait or a recording)");
  add_rule_options(cmd, opt->rule);
  auto* n = cmd->add_option("--samples", opt->samples, "Samples per cycle (default 1000)");
  cmd->add_option(
      "--format", opt->format,
      "json (default), csv, yaml (ROS 1 parameters), ros2 (ROS 2 parameter file) or cpp");
  cmd->add_option("--ros2-node", opt->ros2_node,
                  "Node name of --format ros2 (default " + std::string(io::kDefaultRos2Node) + ")");
  cmd->add_option("--out", opt->out, "Output file (default: standard output)");
  cmd->callback([opt, cf, n] {
    check_int_option("--samples", opt->samples, kMinSamples, kMaxSamples);
    TrustRule rule = rule_from_options(opt->rule, static_cast<int>(opt->samples), "trust");
    const io::TrustFileFormat format =
        opt->format.empty()
            ? (opt->out.empty() || opt->out == "-" ? io::TrustFileFormat::json
                                                   : io::table_file_format_for_path(opt->out))
            : io::parse_table_file_format(opt->format, "--format");
    if (format == io::TrustFileFormat::ros2) {
      check_ros2_node_option(opt->ros2_node);
    }
    const CurveSource source = load_curve_source(opt->gait, cf, opt->curve, n, opt->samples);
    rule.samples = source.curve.samples;  // a curve CSV's rows
    const TrustTable table = make_trust_table(source.curve, rule, source.name);
    write_output(opt->out, io::format_trust(table, format, opt->ros2_node));
    // A table that trusts nothing is valid, but seldom what was meant: say so, and what would.
    const std::string why = explain_untrusted_table(source.curve, rule, table);
    if (!why.empty()) {
      std::fprintf(stderr, "gaittrust: warning: the trust table %s\n", why.c_str());
    }
  });
}

}  // namespace gaittrust::cli
