// `curve --gait F [--samples S] [--flag-spikes] [--out F]`: the model's curve (with a speed_spike
// column under --flag-spikes, conventions.md 17); `curve --recording TRAJ
// --phase-log P [--sensor-axis +z] [--reference travel|+x|-z|...] [--bins S] [--pose-rate-hz R]
// [--out F]`: the curve of recorded motion (conventions.md 15).
#include <gaittrust/error.hpp>
#include <gaittrust/io/curve_csv.hpp>
#include <gaittrust/io/phase_log_file.hpp>
#include <gaittrust/io/recorded_curve_csv.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <gaittrust/model/chain_curve.hpp>
#include <gaittrust/model/curve.hpp>
#include <gaittrust/model/curve_spikes.hpp>
#include <gaittrust/slam/recorded_curve.hpp>
#include <iostream>
#include <memory>

#include "cli/common.hpp"

namespace gaittrust::cli {

namespace {

// "+x", "-x", "+y", "-y", "+z", "-z".
Eigen::Vector3d parse_axis(const std::string& option, const std::string& text, bool travel_too) {
  if (text.size() == 2 && (text[0] == '+' || text[0] == '-') && text[1] >= 'x' && text[1] <= 'z') {
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
    a(text[1] - 'x') = text[0] == '+' ? 1.0 : -1.0;
    return a;
  }
  throw InputError(option, "",
                   std::string("expected ") + (travel_too ? "travel or " : "") +
                       "an axis +x, -x, +y, -y, +z or -z, got '" + text + "'");
}

}  // namespace

void add_curve_command(CLI::App& app) {
  struct Options {
    GaitArgument gait;
    std::string out, recording, phase_log, sensor_axis = "+z", reference = "travel";
    long long samples = kDefaultSamples, bins = kDefaultRecordedBins;
    double pose_rate_hz = 0.0;
    bool flag_spikes = false;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "curve",
      "Deviation curve CSV of a gait (phase,deviation_deg,angular_speed_deg_s) or of a "
      "recorded trajectory");
  add_gait_argument(cmd, opt->gait);
  auto* samples = cmd->add_option("--samples", opt->samples, "Samples per cycle (default 1000)");
  auto* r = cmd->add_option("--recording", opt->recording,
                            "Or: a recorded sensor trajectory (TUM or KITTI, world_from_sensor)");
  auto* p = cmd->add_option("--phase-log", opt->phase_log,
                            "With --recording: the phase log (timestamp_s,phase)");
  auto* axis =
      cmd->add_option("--sensor-axis", opt->sensor_axis,
                      "With --recording: the sensor's axis (default +z, the optical axis)");
  auto* ref = cmd->add_option("--reference", opt->reference,
                              "With --recording: travel (default: the direction of travel over the "
                              "surrounding cycle) or a world axis (+x, -z, ...)");
  auto* bins = cmd->add_option("--bins", opt->bins, "With --recording: phase bins (default 100)");
  auto* rate = cmd->add_option("--pose-rate-hz", opt->pose_rate_hz,
                               "With a KITTI recording: poses per second (row k at k / R s)");
  auto* spikes = cmd->add_flag(
      "--flag-spikes", opt->flag_spikes,
      "With --gait: a fourth column speed_spike, 1 where the speed is an artefact of the chassis' "
      "axes (a flip of the long axis), else 0");
  cmd->add_option("--out", opt->out, "Output file (default: standard output)");
  opt->gait.file_option->excludes(r);
  opt->gait.preset_option->excludes(r);
  for (CLI::Option* o : opt->gait.robot_options) {
    o->excludes(r);  // a recording has no robot model
  }
  cmd->callback([opt, samples, r, p, axis, ref, bins, rate, spikes] {
    if (!r->count()) {
      if (!opt->gait.given()) {
        throw InputError("curve", "",
                         "expected --gait F, --preset NAME or --recording F --phase-log P");
      }
      for (const CLI::Option* o : {p, axis, ref, bins, rate}) {
        if (o->count()) {
          throw InputError(o->get_name(), "", "expected --recording with " + o->get_name());
        }
      }
      check_int_option("--samples", opt->samples, kMinSamples, kMaxSamples);
      const Gait gait = opt->gait.load();
      const DeviationCurve curve =
          compute_curve(gait, opt->gait.robot(gait), static_cast<int>(opt->samples));
      write_output(opt->out, opt->flag_spikes
                                 ? io::format_curve_csv(curve, flag_speed_spikes(curve))
                                 : io::format_curve_csv(curve));
      return;
    }
    if (spikes->count()) {
      throw InputError("--flag-spikes", "",
                       "expected --gait with --flag-spikes (a recorded curve has no chassis)");
    }
    if (samples->count()) {
      throw InputError("--samples", "", "expected --bins with --recording");
    }
    if (!p->count()) {
      throw InputError("--phase-log", "", "expected a phase log with --recording");
    }
    RecordedCurveOptions o;
    o.sensor_axis = parse_axis("--sensor-axis", opt->sensor_axis, false);
    if (opt->reference != "travel") {
      o.reference_axis = parse_axis("--reference", opt->reference, true);
    }
    check_int_option("--bins", opt->bins, kMinSamples, kMaxSamples);
    o.bins = static_cast<int>(opt->bins);
    if (rate->count()) {
      check_number_option("--pose-rate-hz", opt->pose_rate_hz, 1e-6, 1e9);
    }
    Trajectory poses = io::read_trajectory_file(opt->recording);
    for (const auto& w : poses.warnings) {
      std::cerr << "gaittrust: warning: " << w << "\n";
    }
    if (!poses.stamped) {
      if (!rate->count()) {
        throw InputError(opt->recording, "",
                         "expected --pose-rate-hz R for KITTI poses (they have no time stamps)");
      }
      for (auto& pose : poses.poses) {
        pose.timestamp_s /= opt->pose_rate_hz;  // the row index
      }
    } else if (rate->count()) {
      throw InputError("--pose-rate-hz", "",
                       "expected no --pose-rate-hz for a TUM trajectory (it has time stamps)");
    }
    const PhaseLog log = io::read_phase_log(opt->phase_log);
    const RecordedCurve curve = compute_recorded_curve(poses, log, o, opt->recording);
    write_output(opt->out, io::format_recorded_curve_csv(curve, opt->sensor_axis, opt->reference));
    std::cerr << "curve: " << curve.poses_used << " poses over " << curve.cycles << " cycles at "
              << curve.cycles_per_s << " cycles/s on average\n";
  });
}

}  // namespace gaittrust::cli
