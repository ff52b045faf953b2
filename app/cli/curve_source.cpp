#include "cli/curve_source.hpp"

#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/io/recorded_curve_csv.hpp>
#include <gaittrust/model/chain_curve.hpp>

#include "cli/common.hpp"

namespace gaittrust::cli {

CurveSource load_curve_source(const GaitArgument& gait_argument, const CLI::Option* curve_option,
                              const std::string& curve_path, const CLI::Option* samples_option,
                              long long samples) {
  CurveSource out;
  if (curve_option->count()) {
    if (gait_argument.given()) {
      throw InputError("--curve", "", "expected --gait (or --preset) or --curve, not both");
    }
    if (samples_option->count()) {
      throw InputError("--samples", "", "expected no --samples with --curve (its rows are)");
    }
    for (const CLI::Option* o : gait_argument.robot_options) {
      if (o->count()) {
        throw InputError(o->get_name(), "",
                         "expected no " + o->get_name() + " with --curve (a curve has no robot)");
      }
    }
    io::CurveCsv csv = io::read_curve_csv(curve_path);
    out.curve = std::move(csv.curve);
    out.cycles_per_s = csv.cycles_per_s;
    out.from_csv = true;
    return out;
  }
  if (!gait_argument.given()) {
    throw InputError("--gait", "", "expected --gait F, --preset NAME or --curve F.csv");
  }
  check_int_option("--samples", samples, kMinSamples, kMaxSamples);
  const Gait gait = gait_argument.load();
  out.curve = compute_curve(gait, gait_argument.robot(gait), static_cast<int>(samples));
  out.name = gait.name;
  out.cycles_per_s = std::fabs(gait.temporal_freq_rad_s) / (2.0 * 3.14159265358979323846);
  return out;
}

}  // namespace gaittrust::cli
