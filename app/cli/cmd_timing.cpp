// `timing (--gait F | --curve F.csv [--curve-cycles-per-s R]) (--trust F | --threshold-deg T |
// --window W)
//  (--max-speed-deg-s V | --blur-px B [--exposure-s E] [--focal-px FX])
//  (--cycles-per-s C | --average-cycles-per-s A) [--samples S] [--fps N]
//  [--format json|csv|yaml|ros2|cpp] [--ros2-node NAME] [--out F]`: the least-slowdown timing warp
//  and its summary on stderr.
#include <cmath>
#include <cstdio>
#include <gaittrust/curve.hpp>
#include <gaittrust/error.hpp>
#include <gaittrust/io/number_format.hpp>
#include <gaittrust/io/timing_file.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/timing_design.hpp>
#include <gaittrust/trust.hpp>
#include <iostream>
#include <limits>
#include <memory>

#include "cli/common.hpp"
#include "cli/curve_source.hpp"

namespace gaittrust::cli {

namespace {

void check_positive(const std::string& option, double value) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw InputError(option, "", "expected a finite number > 0, got " + io::format_number(value));
  }
}

std::string fmt(const char* spec, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, spec, v);
  return buf;
}

}  // namespace

void add_timing_command(CLI::App& app) {
  struct Options {
    std::string gait, curve, trust, out, format,
        ros2_node = std::string(io::kDefaultTimingRos2Node);
    double curve_rate = 0.0;
    double threshold_deg = 0.0, window = 0.0, max_speed = 0.0, blur_px = 0.0;
    double exposure_s = kDefaultExposureS, focal_px = kDefaultFocalPx;
    double base = 0.0, average = 0.0, fps = kDefaultCameraFps;
    long long samples = kDefaultSamples;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "timing", "Least-slowdown gait timing: the head turns at most V deg/s where trusted");
  auto* g = cmd->add_option("--gait", opt->gait, "Gait file (*.gait.json)");
  auto* cf = cmd->add_option("--curve", opt->curve,
                             "Or: a curve CSV (gaittrust curve, of a gait or a recording)");
  auto* cr = cmd->add_option("--curve-cycles-per-s", opt->curve_rate,
                             "The rate a --curve CSV's angular speeds are at, for a CSV that "
                             "does not say (gaittrust curve --gait: the gait's own rate)");
  auto* tf = cmd->add_option("--trust", opt->trust, "Trust table file (JSON, CSV or YAML)");
  auto* t = cmd->add_option("--threshold-deg", opt->threshold_deg,
                            "Trusted where the deviation is at most T degrees");
  auto* w = cmd->add_option("--window", opt->window,
                            "Trusted on an interval of this phase width around each minimum");
  tf->excludes(t)->excludes(w);
  t->excludes(w);
  auto* v = cmd->add_option("--max-speed-deg-s", opt->max_speed,
                            "Head speed limit where trusted (deg/s)");
  auto* b = cmd->add_option("--blur-px", opt->blur_px,
                            "Blur limit where trusted (px): V = B / (FX * E) rad/s");
  v->excludes(b);
  cmd->add_option("--exposure-s", opt->exposure_s, "Exposure time (s, default 1/60)");
  cmd->add_option("--focal-px", opt->focal_px, "Focal length (px, default 609)");
  auto* c = cmd->add_option("--cycles-per-s", opt->base, "Base rate outside the slowed phases");
  auto* a = cmd->add_option("--average-cycles-per-s", opt->average,
                            "Average rate: the base rate is found so a cycle lasts 1/A s");
  c->excludes(a);
  auto* n = cmd->add_option("--samples", opt->samples, "Samples per cycle (default 1000)");
  cmd->add_option("--fps", opt->fps, "Camera frame rate for the summary (default 30)");
  cmd->add_option(
      "--format", opt->format,
      "json (default), csv, yaml (ROS 1 parameters), ros2 (ROS 2 parameter file) or cpp");
  cmd->add_option(
      "--ros2-node", opt->ros2_node,
      "Node name of --format ros2 (default " + std::string(io::kDefaultTimingRos2Node) + ")");
  cmd->add_option("--out", opt->out, "Output file (default: standard output)");
  cmd->callback([opt, g, cf, cr, n, tf, t, w, v, b, c, a] {
    if (!tf->count() && !t->count() && !w->count()) {
      throw InputError("timing", "", "expected one of --trust, --threshold-deg or --window");
    }
    if (!v->count() && !b->count()) {
      throw InputError("timing", "", "expected one of --max-speed-deg-s or --blur-px");
    }
    if (!c->count() && !a->count()) {
      throw InputError("timing", "", "expected one of --cycles-per-s or --average-cycles-per-s");
    }
    check_positive("--exposure-s", opt->exposure_s);
    check_positive("--focal-px", opt->focal_px);
    double limit_deg_s = opt->max_speed;
    if (b->count()) {
      check_positive("--blur-px", opt->blur_px);
      limit_deg_s = blur_limit_deg_s(opt->blur_px, opt->exposure_s, opt->focal_px);
    }
    if (v->count()) {
      check_positive("--max-speed-deg-s", limit_deg_s);
    } else if (!(std::isfinite(limit_deg_s) && limit_deg_s > 0.0)) {
      throw InputError("--blur-px", "",
                       "expected a limit B / (FX * E) that is a finite number > 0 deg/s, got " +
                           io::format_number(limit_deg_s) + " from --blur-px " +
                           io::format_number(opt->blur_px) + ", --focal-px " +
                           io::format_number(opt->focal_px) + ", --exposure-s " +
                           io::format_number(opt->exposure_s));
    }
    check_positive(c->count() ? "--cycles-per-s" : "--average-cycles-per-s",
                   c->count() ? opt->base : opt->average);
    check_positive("--fps", opt->fps);
    check_int_option("--samples", opt->samples, kMinSamples, kMaxSamples);
    const io::TimingFileFormat format =
        opt->format.empty()
            ? (opt->out.empty() || opt->out == "-" ? io::TimingFileFormat::json
                                                   : io::timing_file_format_for_path(opt->out))
            : io::parse_timing_file_format(opt->format, "--format");
    if (format == io::TimingFileFormat::ros2) {
      check_ros2_node_option(opt->ros2_node);
    }

    if (cr->count()) {
      if (!cf->count()) {
        throw InputError("--curve-cycles-per-s", "", "expected --curve with --curve-cycles-per-s");
      }
      check_positive("--curve-cycles-per-s", opt->curve_rate);
    }
    CurveSource source = load_curve_source(g, opt->gait, cf, opt->curve, n, opt->samples);
    if (source.from_csv) {
      // The designer needs the head's turn per cycle: the CSV's deg/s over the rate they are at.
      if (source.cycles_per_s && cr->count()) {
        throw InputError("--curve-cycles-per-s", "",
                         "expected no --curve-cycles-per-s: " + opt->curve + " gives its rate (" +
                             io::format_number(*source.cycles_per_s) + " cycles/s)");
      }
      if (!source.cycles_per_s && !cr->count()) {
        throw InputError(opt->curve, "",
                         "expected the rate its angular speeds are at: this curve CSV does not "
                         "say (a gaittrust curve --gait one), give --curve-cycles-per-s R (the "
                         "gait's temporal frequency / 2 pi)");
      }
      const double from = source.cycles_per_s.value_or(1.0);
      const double to = source.cycles_per_s.value_or(opt->curve_rate);
      for (double& w_rad_cycle : source.curve.angular_speed_rad_cycle) {
        w_rad_cycle *= from / to;
      }
      source.curve.temporal_freq_rad_s = 2.0 * 3.14159265358979323846 * to;
    }
    TrustTable trust;
    const int samples = source.curve.samples;
    if (tf->count()) {
      trust = io::read_trust_file(opt->trust);
      if (!source.from_csv && !trust.gait.empty() && trust.gait != source.name) {
        std::cerr << "gaittrust: warning: " << opt->trust << " is a trust table of gait '"
                  << trust.gait << "', the gait is '" << source.name << "'\n";
      }
    }
    const DeviationCurve& curve = source.curve;
    if (!tf->count()) {
      TrustRule rule;
      rule.kind = t->count() ? TrustRuleKind::threshold : TrustRuleKind::window;
      rule.threshold_deg = opt->threshold_deg;
      rule.window = opt->window;
      rule.samples = samples;
      try {
        validate(rule, "timing");
      } catch (const InputError& e) {
        throw InputError(t->count() ? "--threshold-deg" : "--window", "", e.expected());
      }
      trust = make_trust_table(curve, rule, source.name);
    }
    std::optional<TimingDesigner> designer;
    try {
      designer.emplace(curve, trust, limit_deg_s);
    } catch (const InputError& e) {
      throw InputError(tf->count() ? opt->trust : "timing", "", e.expected());
    }
    double base = opt->base;
    if (a->count()) {
      const auto solved = designer->base_rate_for_cycle_time(1.0 / opt->average);
      if (!solved) {
        const double least_s = designer->min_cycle_time_s();
        throw InputError("--average-cycles-per-s", "",
                         "expected an average rate below " + io::format_number(1.0 / least_s) +
                             " cycles/s: at " + io::format_number(limit_deg_s) +
                             " deg/s the trusted phases alone take " + io::format_number(least_s) +
                             " s, so no base rate makes a cycle of " +
                             io::format_number(1.0 / opt->average) + " s");
      }
      base = *solved;
    }
    const TimingTable table = designer->design(base, source.name, trust.sensor);
    try {
      // Extreme limits or rates overflow the cycle, or leave stretches too short to add to it.
      validate(table, "timing");
    } catch (const InputError& e) {
      throw InputError(a->count() ? "--average-cycles-per-s" : "--cycles-per-s", "",
                       "expected a rate and limit whose warp double precision can hold: at " +
                           io::format_number(base) + " cycles/s and " +
                           io::format_number(limit_deg_s) + " deg/s, with the head at up to " +
                           io::format_number(designer->peak_trusted_speed_deg_s(base, false)) +
                           " deg/s where trusted uniformly, its " + e.where() +
                           " fails: " + e.expected());
    }

    // The summary: what the warp costs and what it buys.
    const double uniform_s = 1.0 / base;
    const double peak_uniform = designer->peak_trusted_speed_deg_s(base, false);
    const double peak_warped = designer->peak_trusted_speed_deg_s(base, true);
    const double trusted_s = designer->trusted_time_s(base);
    std::string s = "timing: " + (source.from_csv ? "curve " + opt->curve : "gait " + source.name) +
                    ", head speed at most " + fmt("%.4g", limit_deg_s) + " deg/s where trusted";
    if (b->count()) {
      s += " (blur " + fmt("%.4g", opt->blur_px) + " px)";
    }
    s += "\n  base rate " + fmt("%.6g", base) + " cycles/s";
    if (a->count()) {
      s += " (found for an average rate of " + fmt("%.6g", opt->average) + " cycles/s)";
    }
    s += "\n  cycle time " + fmt("%.6g", table.cycle_time_s) + " s against " +
         fmt("%.6g", uniform_s) + " s uniform at the base rate (x" +
         fmt("%.4g", table.cycle_time_s / uniform_s) + ")";
    s += "\n  trusted: " + fmt("%.4g", 100.0 * trust.trusted_fraction()) + " % of the phase, " +
         fmt("%.4g", 100.0 * table.trusted_time_share) + " % of the warped cycle's time";
    s += "\n  trusted frames per cycle at " + fmt("%.4g", opt->fps) +
         " fps: " + fmt("%.4g", trusted_s * opt->fps) + " (uniform at the base rate: " +
         fmt("%.4g", trust.trusted_fraction() * uniform_s * opt->fps) + ")";
    s += "\n  worst blur where trusted: " +
         fmt("%.4g", blur_px(peak_warped, opt->exposure_s, opt->focal_px)) + " px warped, " +
         fmt("%.4g", blur_px(peak_uniform, opt->exposure_s, opt->focal_px)) + " px uniform (" +
         fmt("%.4g", opt->exposure_s) + " s exposure, " + fmt("%.4g", opt->focal_px) +
         " px focal length)\n";
    if (a->count()) {
      // The fair comparison at the same locomotion speed: the uniform gait at the average rate.
      s += "  uniform at the average rate instead: " +
           fmt("%.4g", trust.trusted_fraction() / opt->average * opt->fps) +
           " trusted frames per cycle, worst blur " +
           fmt("%.4g", blur_px(designer->peak_trusted_speed_deg_s(opt->average, false),
                               opt->exposure_s, opt->focal_px)) +
           " px\n";
    }
    if (designer->is_identity(base)) {
      s += "  the gait already meets the limit at this rate: the warp is the identity\n";
    }
    // After the output, so a failed write leaves one error line and no summary.
    write_output(opt->out, io::format_timing(table, format, opt->ros2_node));
    std::cerr << s;
  });
}

}  // namespace gaittrust::cli
