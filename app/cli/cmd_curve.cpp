// `curve --gait F [--samples S] [--out F]`.
#include <gaittrust/curve.hpp>
#include <gaittrust/io/curve_csv.hpp>
#include <memory>

#include "cli/common.hpp"

namespace gaittrust::cli {

void add_curve_command(CLI::App& app) {
  struct Options {
    std::string gait, out;
    long long samples = kDefaultSamples;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd =
      app.add_subcommand("curve", "Deviation curve CSV: phase,deviation_deg,angular_speed_deg_s");
  cmd->add_option("--gait", opt->gait, "Gait file (*.gait.json)")->required();
  cmd->add_option("--samples", opt->samples, "Samples per cycle (default 1000)");
  cmd->add_option("--out", opt->out, "Output file (default: standard output)");
  cmd->callback([opt] {
    check_int_option("--samples", opt->samples, kMinSamples, kMaxSamples);
    const Gait gait = load_gait(opt->gait);
    const DeviationCurve curve = compute_curve(gait, static_cast<int>(opt->samples));
    write_output(opt->out, io::format_curve_csv(curve));
  });
}

}  // namespace gaittrust::cli
