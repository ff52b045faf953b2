// `sweep --gait F --vary KEY=START:STOP:COUNT [--vary ...] --threshold-deg T [--samples S]
//  [--threads N] [--out F]`.
#include <gaittrust/model/parameter_registry.hpp>
#include <gaittrust/text/number_format.hpp>
#include <gaittrust/trust/sweep.hpp>
#include <gaittrust/trust/trust.hpp>
#include <memory>

#include "cli/common.hpp"

namespace gaittrust::cli {

void add_sweep_command(CLI::App& app) {
  struct Options {
    GaitArgument gait;
    std::string out;
    std::vector<std::string> vary;
    double threshold_deg = 0.0;
    long long samples = 1000, threads = 0;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("sweep", "Deviation and trusted fraction over a parameter grid");
  add_gait_argument(cmd, opt->gait, "Base gait file (*.gait.json)");
  cmd->add_option("--vary", opt->vary,
                  "KEY=START:STOP:COUNT, a gait-file key path, each key once; repeatable. KEY: " +
                      parameter_key_list(gait_parameters()))
      ->required();
  cmd->add_option("--threshold-deg", opt->threshold_deg, "Trusted where the deviation is at most T")
      ->required();
  cmd->add_option("--samples", opt->samples, "Samples per cycle (default 1000)");
  cmd->add_option("--threads", opt->threads,
                  "Worker threads, 1 to 4 x the hardware threads (default 0: all cores)");
  cmd->add_option("--out", opt->out, "Output file (default: standard output)");
  cmd->callback([opt] {
    check_int_option("--samples", opt->samples, kMinSamples, kMaxSamples);
    check_sweep_threads(opt->threads, "--threads");
    check_number_option("--threshold-deg", opt->threshold_deg, 0.0, 180.0);
    std::vector<SweepAxis> axes;
    for (const auto& v : opt->vary) {
      axes.push_back(parse_sweep_axis(v, "--vary " + v));
    }
    const Gait base = opt->gait.load();
    ProgressBar bar("sweep");
    SweepOptions options;
    options.threshold_deg = opt->threshold_deg;
    options.samples = static_cast<int>(opt->samples);
    options.threads = static_cast<int>(opt->threads);
    options.robot = opt->gait.robot(base);
    if (bar.enabled()) {
      options.progress = [&bar](long long done, long long total) { bar.update(done, total); };
    }
    const auto rows = run_sweep(base, axes, options);
    std::string out;
    out.reserve(rows.size() * 80 + 128);
    for (const auto& a : axes) {
      out += a.key + ",";
    }
    out += "max_deviation_deg,min_deviation_deg,trusted_fraction\n";
    for (const auto& row : rows) {
      for (double v : row.values) {
        out += io::format_number(v) + ",";
      }
      out += io::format_number(row.max_deviation_deg) + "," +
             io::format_number(row.min_deviation_deg) + "," +
             io::format_number(row.trusted_fraction) + "\n";
    }
    write_output(opt->out, out);
  });
}

}  // namespace gaittrust::cli
