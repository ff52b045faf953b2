// `timing (--gait F | --curve F.csv [--curve-cycles-per-s R]) (--trust F | --threshold-deg T |
// --window W)
//  (--max-speed-deg-s V | --blur-px B [--exposure-s E] [--focal-px FX])
//  (--cycles-per-s C | --average-cycles-per-s A) [--samples S] [--fps N]
//  [--max-joint-speed W] [--max-phase-accel A]
//  [--format json|csv|yaml|ros2|cpp] [--ros2-node NAME] [--out F]`: the least-slowdown timing warp
//  (with W or A: the servo-feasible one, conventions.md 21) and its summary on stderr.
#include <cmath>
#include <cstdio>
#include <gaittrust/error.hpp>
#include <gaittrust/io/timing_file.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/model/curve.hpp>
#include <gaittrust/model/robot_chain.hpp>
#include <gaittrust/text/number_format.hpp>
#include <gaittrust/timing/servo_feasible_timing.hpp>
#include <gaittrust/timing/timing_design.hpp>
#include <gaittrust/timing/timing_servo_check.hpp>
#include <gaittrust/trust/trust.hpp>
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

// A sanity limit on the base rate, the rate of the untrusted phases: a snake robot's servos do not
// run a gait cycle faster than this (the workbench's rate sliders stop here too). A timing above
// it is written, with a warning (docs/cli.md).
constexpr double kSaneMaxBaseCyclesPerS = 5.0;

// The command's options, and the CLI11 options whose presence matters.
struct TimingOptions {
  GaitArgument gait;
  std::string curve, trust, out, format, ros2_node = std::string(io::kDefaultTimingRos2Node);
  double curve_rate = 0.0;
  double threshold_deg = 0.0, window = 0.0, max_speed = 0.0, blur_px = 0.0;
  double exposure_s = kDefaultExposureS, focal_px = kDefaultFocalPx;
  double base = 0.0, average = 0.0, fps = kDefaultCameraFps;
  long long samples = kDefaultSamples;
  double max_joint_speed = 0.0, max_phase_accel = 0.0;
  CLI::Option *joint_speed_option = nullptr, *phase_accel_option = nullptr;
  CLI::Option *curve_option = nullptr, *curve_rate_option = nullptr;
  CLI::Option *samples_option = nullptr, *trust_option = nullptr, *threshold_option = nullptr;
  CLI::Option *window_option = nullptr, *max_speed_option = nullptr, *blur_option = nullptr;
  CLI::Option *base_option = nullptr, *average_option = nullptr;
};

void add_timing_options(CLI::App& cmd, TimingOptions& o) {
  add_gait_argument(&cmd, o.gait);
  o.curve_option = cmd.add_option("--curve", o.curve,
                                  "Or: a curve CSV (gaittrust curve, of a gait or a recording)");
  o.curve_rate_option =
      cmd.add_option("--curve-cycles-per-s", o.curve_rate,
                     "The rate a --curve CSV's angular speeds are at, for a CSV that "
                     "does not say (gaittrust curve --gait: the gait's own rate)");
  o.trust_option = cmd.add_option("--trust", o.trust, "Trust table file (JSON, CSV or YAML)");
  o.threshold_option = cmd.add_option("--threshold-deg", o.threshold_deg,
                                      "Trusted where the deviation is at most T degrees");
  o.window_option = cmd.add_option(
      "--window", o.window, "Trusted on an interval of this phase width around each minimum");
  o.trust_option->excludes(o.threshold_option)->excludes(o.window_option);
  o.threshold_option->excludes(o.window_option);
  o.max_speed_option =
      cmd.add_option("--max-speed-deg-s", o.max_speed, "Head speed limit where trusted (deg/s)");
  o.blur_option = cmd.add_option("--blur-px", o.blur_px,
                                 "Blur limit where trusted (px): V = B / (FX * E) rad/s");
  o.max_speed_option->excludes(o.blur_option);
  cmd.add_option("--exposure-s", o.exposure_s, "Exposure time (s, default 1/60)");
  cmd.add_option("--focal-px", o.focal_px, "Focal length (px, default 609)");
  o.base_option = cmd.add_option("--cycles-per-s", o.base, "Base rate outside the slowed phases");
  o.average_option = cmd.add_option("--average-cycles-per-s", o.average,
                                    "Average rate: the base rate is found so a cycle lasts 1/A s");
  o.base_option->excludes(o.average_option);
  o.samples_option = cmd.add_option("--samples", o.samples, "Samples per cycle (default 1000)");
  o.joint_speed_option = cmd.add_option(
      "--max-joint-speed", o.max_joint_speed,
      "Joint speed limit W (rad/s) anywhere in the cycle (default: the robot's, when it has one; "
      "0: none)");
  o.phase_accel_option = cmd.add_option(
      "--max-phase-accel", o.max_phase_accel,
      "Bound on the phase rate's change (cycles/s^2; default none; 0: a constant rate)");
  cmd.add_option("--fps", o.fps, "Camera frame rate for the summary (default 30)");
  cmd.add_option(
      "--format", o.format,
      "json (default), csv, yaml (ROS 1 parameters), ros2 (ROS 2 parameter file) or cpp");
  cmd.add_option(
      "--ros2-node", o.ros2_node,
      "Node name of --format ros2 (default " + std::string(io::kDefaultTimingRos2Node) + ")");
  cmd.add_option("--out", o.out, "Output file (default: standard output)");
}

// One of each alternative given, and the head speed limit they make (deg/s).
double checked_speed_limit_deg_s(const TimingOptions& o) {
  if (!o.trust_option->count() && !o.threshold_option->count() && !o.window_option->count()) {
    throw InputError("timing", "", "expected one of --trust, --threshold-deg or --window");
  }
  if (!o.max_speed_option->count() && !o.blur_option->count()) {
    throw InputError("timing", "", "expected one of --max-speed-deg-s or --blur-px");
  }
  if (!o.base_option->count() && !o.average_option->count()) {
    throw InputError("timing", "", "expected one of --cycles-per-s or --average-cycles-per-s");
  }
  check_positive("--exposure-s", o.exposure_s);
  check_positive("--focal-px", o.focal_px);
  double limit_deg_s = o.max_speed;
  if (o.blur_option->count()) {
    check_positive("--blur-px", o.blur_px);
    limit_deg_s = blur_limit_deg_s(o.blur_px, o.exposure_s, o.focal_px);
  }
  if (o.max_speed_option->count()) {
    check_positive("--max-speed-deg-s", limit_deg_s);
  } else if (!(std::isfinite(limit_deg_s) && limit_deg_s > 0.0)) {
    throw InputError("--blur-px", "",
                     "expected a limit B / (FX * E) that is a finite number > 0 deg/s, got " +
                         io::format_number(limit_deg_s) + " from --blur-px " +
                         io::format_number(o.blur_px) + ", --focal-px " +
                         io::format_number(o.focal_px) + ", --exposure-s " +
                         io::format_number(o.exposure_s));
  }
  return limit_deg_s;
}

io::TimingFileFormat checked_output_format(const TimingOptions& o) {
  const io::TimingFileFormat format =
      o.format.empty() ? (o.out.empty() || o.out == "-" ? io::TimingFileFormat::json
                                                        : io::table_file_format_for_path(o.out))
                       : io::parse_table_file_format(o.format, "--format");
  if (format == io::TimingFileFormat::ros2) {
    check_ros2_node_option(o.ros2_node);
  }
  return format;
}

// The curve, its angular speeds per cycle at the rate they were recorded at (a curve CSV's own
// or --curve-cycles-per-s).
CurveSource load_timing_curve(TimingOptions& o) {
  if (o.curve_rate_option->count()) {
    if (!o.curve_option->count()) {
      throw InputError("--curve-cycles-per-s", "", "expected --curve with --curve-cycles-per-s");
    }
    check_positive("--curve-cycles-per-s", o.curve_rate);
  }
  CurveSource source =
      load_curve_source(o.gait, o.curve_option, o.curve, o.samples_option, o.samples);
  if (source.from_csv) {
    // The designer needs the head's turn per cycle: the CSV's deg/s over the rate they are at.
    if (source.cycles_per_s && o.curve_rate_option->count()) {
      throw InputError("--curve-cycles-per-s", "",
                       "expected no --curve-cycles-per-s: " + o.curve + " gives its rate (" +
                           io::format_number(*source.cycles_per_s) + " cycles/s)");
    }
    if (!source.cycles_per_s && !o.curve_rate_option->count()) {
      throw InputError(o.curve, "",
                       "expected the rate its angular speeds are at: this curve CSV does not "
                       "say (a gaittrust curve --gait one), give --curve-cycles-per-s R (the "
                       "gait's temporal frequency / 2 pi)");
    }
    const double from = source.cycles_per_s.value_or(1.0);
    const double to = source.cycles_per_s.value_or(o.curve_rate);
    for (double& w_rad_cycle : source.curve.angular_speed_rad_cycle) {
      w_rad_cycle *= from / to;
    }
    source.curve.temporal_freq_rad_s = 2.0 * 3.14159265358979323846 * to;
  }
  return source;
}

// The --trust file, or the table of the --threshold-deg or --window rule on the curve.
TrustTable timing_trust_table(const TimingOptions& o, const CurveSource& source) {
  if (o.trust_option->count()) {
    TrustTable trust = io::read_trust_file(o.trust);
    if (!source.from_csv && !trust.gait.empty() && trust.gait != source.name) {
      std::cerr << "gaittrust: warning: " << o.trust << " is a trust table of gait '" << trust.gait
                << "', the gait is '" << source.name << "'\n";
    }
    return trust;
  }
  TrustRule rule;
  rule.kind = o.threshold_option->count() ? TrustRuleKind::threshold : TrustRuleKind::window;
  rule.threshold_deg = o.threshold_deg;
  rule.window = o.window;
  rule.samples = source.curve.samples;
  try {
    validate(rule, "timing");
  } catch (const InputError& e) {
    throw InputError(o.threshold_option->count() ? "--threshold-deg" : "--window", "",
                     e.expected());
  }
  return make_trust_table(source.curve, rule, source.name);
}

// --cycles-per-s, or the base rate that makes a cycle last 1 / --average-cycles-per-s.
double base_rate(const TimingOptions& o, const TimingDesigner& designer, double limit_deg_s) {
  if (!o.average_option->count()) {
    return o.base;
  }
  const auto solved = designer.base_rate_for_cycle_time(1.0 / o.average);
  if (!solved) {
    const double least_s = designer.min_cycle_time_s();
    throw InputError("--average-cycles-per-s", "",
                     "expected an average rate below " + io::format_number(1.0 / least_s) +
                         " cycles/s: at " + io::format_number(limit_deg_s) +
                         " deg/s the trusted phases alone take " + io::format_number(least_s) +
                         " s, so no base rate makes a cycle of " +
                         io::format_number(1.0 / o.average) + " s");
  }
  return *solved;
}

TimingTable design_timing_table(const TimingOptions& o, const TimingDesigner& designer, double base,
                                double limit_deg_s, const std::string& gait,
                                const std::string& sensor) {
  const TimingTable table = designer.design(base, gait, sensor);
  try {
    // Extreme limits or rates overflow the cycle, or leave stretches too short to add to it.
    validate(table, "timing");
  } catch (const InputError& e) {
    throw InputError(o.average_option->count() ? "--average-cycles-per-s" : "--cycles-per-s", "",
                     "expected a rate and limit whose warp double precision can hold: at " +
                         io::format_number(base) + " cycles/s and " +
                         io::format_number(limit_deg_s) + " deg/s, with the head at up to " +
                         io::format_number(designer.peak_trusted_speed_deg_s(base, false)) +
                         " deg/s where trusted uniformly, its " + e.where() +
                         " fails: " + e.expected());
  }
  return table;
}

// The summary on stderr: what the warp costs and what it buys.
std::string timing_summary(const TimingOptions& o, const CurveSource& source,
                           const TrustTable& trust, const TimingDesigner& designer,
                           const TimingTable& table, double base, double limit_deg_s) {
  const double uniform_s = 1.0 / base;
  const double peak_uniform = designer.peak_trusted_speed_deg_s(base, false);
  const double peak_warped = designer.peak_trusted_speed_deg_s(base, true);
  const double trusted_s = designer.trusted_time_s(base);
  std::string s = "timing: " + (source.from_csv ? "curve " + o.curve : "gait " + source.name) +
                  ", head speed at most " + fmt("%.4g", limit_deg_s) + " deg/s where trusted";
  if (o.blur_option->count()) {
    s += " (blur " + fmt("%.4g", o.blur_px) + " px)";
  }
  s += "\n  base rate " + fmt("%.6g", base) + " cycles/s";
  if (o.average_option->count()) {
    s += " (found for an average rate of " + fmt("%.6g", o.average) + " cycles/s)";
  }
  s += "\n  cycle time " + fmt("%.6g", table.cycle_time_s) + " s against " +
       fmt("%.6g", uniform_s) + " s uniform at the base rate (x" +
       fmt("%.4g", table.cycle_time_s / uniform_s) + ")";
  s += "\n  trusted: " + fmt("%.4g", 100.0 * trust.trusted_fraction()) + " % of the phase, " +
       fmt("%.4g", 100.0 * table.trusted_time_share) + " % of the warped cycle's time";
  s += "\n  trusted frames per cycle at " + fmt("%.4g", o.fps) +
       " fps: " + fmt("%.4g", trusted_s * o.fps) +
       " (uniform at the base rate: " + fmt("%.4g", trust.trusted_fraction() * uniform_s * o.fps) +
       ")";
  s += "\n  worst blur where trusted: " +
       fmt("%.4g", blur_px(peak_warped, o.exposure_s, o.focal_px)) + " px warped, " +
       fmt("%.4g", blur_px(peak_uniform, o.exposure_s, o.focal_px)) + " px uniform (" +
       fmt("%.4g", o.exposure_s) + " s exposure, " + fmt("%.4g", o.focal_px) +
       " px focal length)\n";
  if (o.average_option->count()) {
    // The fair comparison at the same locomotion speed: the uniform gait at the average rate.
    s += "  uniform at the average rate instead: " +
         fmt("%.4g", trust.trusted_fraction() / o.average * o.fps) +
         " trusted frames per cycle, worst blur " +
         fmt("%.4g", blur_px(designer.peak_trusted_speed_deg_s(o.average, false), o.exposure_s,
                             o.focal_px)) +
         " px\n";
  }
  if (designer.is_identity(base)) {
    s += "  the gait already meets the limit at this rate: the warp is the identity\n";
  }
  return s;
}

// The servo limits (conventions.md 21): --max-joint-speed (default: the robot's, when it has one;
// 0: none) and --max-phase-accel. Neither: the head designer's table alone.
struct ServoChoice {
  ServoLimits limits;
  std::string speed_from;  // where W came from, for the summary
};

std::optional<ServoChoice> servo_choice(const TimingOptions& o, const CurveSource& source) {
  ServoChoice c;
  auto check = [](const char* option, double v, const char* unit) {
    if (!(std::isfinite(v) && v >= 0.0)) {
      throw InputError(
          option, "",
          std::string("expected a finite number >= 0 ") + unit + ", got " + io::format_number(v));
    }
  };
  if (o.joint_speed_option->count()) {
    check("--max-joint-speed", o.max_joint_speed, "rad/s (0: none)");
    if (o.max_joint_speed > 0.0) {
      c.limits.max_joint_speed_rad_s = o.max_joint_speed;
      c.speed_from = "--max-joint-speed";
    }
  } else if (std::isfinite(robot_joint_speed_limit_rad_s(source.curve))) {
    c.limits.max_joint_speed_rad_s = robot_joint_speed_limit_rad_s(source.curve);
    c.speed_from = source.curve.robot && std::isfinite(source.curve.robot->max_joint_speed_rad_s())
                       ? "the robot's URDF limit"
                       : "robot.max_joint_speed_rad_s";
  }
  if (o.phase_accel_option->count()) {
    check("--max-phase-accel", o.max_phase_accel, "cycles/s^2 (0: a constant rate)");
    c.limits.max_phase_accel_cycles_per_s2 = o.max_phase_accel;
  }
  if (std::isinf(c.limits.max_joint_speed_rad_s) &&
      std::isinf(c.limits.max_phase_accel_cycles_per_s2)) {
    return std::nullopt;
  }
  if (!source.curve.gait) {
    throw InputError(o.joint_speed_option->count() ? "--max-joint-speed" : "--max-phase-accel", "",
                     "expected --gait (or --preset) with it: a curve CSV has no joints");
  }
  return c;
}

// Why no servo-feasible warp reaches the average rate: the highest, and the tightest caps.
std::string unreachable_servo_rate(const TimingOptions& o, const ServoChoice& c,
                                   const ServoFeasibleDesigner& servo, double limit_deg_s) {
  const ServoTimingBound joint = servo.tightest_bound(ServoTimingBound::Kind::joint_speed);
  const ServoTimingBound head = servo.tightest_bound(ServoTimingBound::Kind::head_speed);
  std::string s = "expected an average rate of at most " +
                  io::format_number(servo.highest_average_rate()) +
                  " cycles/s (the highest the servo-feasible timing reaches), got " +
                  io::format_number(o.average) + ": ";
  std::string joint_text, head_text;
  if (joint.kind != ServoTimingBound::Kind::none) {
    joint_text = "joint " + std::to_string(joint.joint) + " turns " +
                 fmt("%.6g", joint.joint_rate_rad_cycle) + " rad per cycle at phase " +
                 fmt("%.4f", joint.phase) + ", so its limit of " +
                 fmt("%.6g", c.limits.max_joint_speed_rad_s) + " rad/s (" + c.speed_from +
                 ") allows at most " + fmt("%.6g", joint.rate_cycles_per_s) + " cycles/s there";
  }
  if (head.kind != ServoTimingBound::Kind::none) {
    head_text = "the head speed limit of " + fmt("%.6g", limit_deg_s) +
                " deg/s where trusted allows at most " + fmt("%.6g", head.rate_cycles_per_s) +
                " cycles/s at phase " + fmt("%.4f", head.phase);
  }
  const bool head_first = head.kind != ServoTimingBound::Kind::none &&
                          (joint.kind == ServoTimingBound::Kind::none ||
                           head.rate_cycles_per_s < joint.rate_cycles_per_s);
  s += head_first ? head_text + (joint_text.empty() ? "" : "; " + joint_text)
                  : joint_text + (head_text.empty() ? "" : "; " + head_text);
  if (std::isfinite(c.limits.max_phase_accel_cycles_per_s2)) {
    s += "; with the phase rate changing by at most " +
         fmt("%.6g", c.limits.max_phase_accel_cycles_per_s2) +
         " cycles/s^2 it cannot rise fast enough between them to make up the time";
  }
  return s;
}

TimingTable servo_timing_table(const TimingOptions& o, const ServoChoice& c,
                               const ServoFeasibleDesigner& servo, double limit_deg_s,
                               const std::string& gait, const std::string& sensor) {
  TimingTable table;
  if (o.average_option->count()) {
    std::optional<TimingTable> t = servo.design_average(o.average, gait, sensor);
    if (!t) {
      throw InputError("--average-cycles-per-s", "",
                       unreachable_servo_rate(o, c, servo, limit_deg_s));
    }
    table = std::move(*t);
  } else {
    table = servo.design_base(o.base, gait, sensor);
  }
  try {
    validate(table, "timing");
  } catch (const InputError& e) {
    throw InputError(o.average_option->count() ? "--average-cycles-per-s" : "--cycles-per-s", "",
                     "expected a rate and limits whose warp double precision can hold: its " +
                         e.where() + " fails: " + e.expected());
  }
  return table;
}

// What the servo-feasible table asks of the joints, against the uniform timing at its average.
std::string servo_summary(const ServoChoice& c, const ServoFeasibleDesigner& servo,
                          const TimingTable& table, const Gait& gait) {
  const TimingServoDemand d = timing_servo_demand(table, gait, kServoTimingCells);
  const double average = 1.0 / table.cycle_time_s;
  const TimingServoDemand u = timing_servo_demand(uniform_timing(average, gait.name), gait, 2);
  const double w = c.limits.max_joint_speed_rad_s, a = c.limits.max_phase_accel_cycles_per_s2;
  std::string s =
      "  servo-feasible: joints at most " +
      (std::isfinite(w) ? fmt("%.6g", w) + " rad/s (" + c.speed_from + ")" : "any speed") +
      " anywhere in the cycle, phase acceleration at most " +
      (std::isfinite(a) ? fmt("%.6g", a) + " cycles/s^2" : "any (not bounded)") + "\n";
  s += "  highest feasible average rate " + fmt("%.6g", servo.highest_average_rate()) +
       " cycles/s\n";
  s += "  the warp: joints up to " + fmt("%.6g", d.peak_joint_speed_rad_s) + " rad/s (joint " +
       std::to_string(d.peak_joint) + ", phase " + fmt("%.4f", d.peak_joint_phase) +
       "), phase acceleration up to " + fmt("%.6g", d.peak_phase_accel_cycles_per_s2) +
       " cycles/s^2, " + std::to_string(table.knot_phase.size()) + " knots\n";
  s += "  uniform at the same average rate (" + fmt("%.6g", average) + " cycles/s): joints up to " +
       fmt("%.6g", u.peak_joint_speed_rad_s) + " rad/s (joint " + std::to_string(u.peak_joint) +
       ")\n";
  return s;
}

void warn_fast_base(const TimingOptions& o, double base) {
  if (base > kSaneMaxBaseCyclesPerS) {
    std::cerr << "gaittrust: warning: the untrusted phases run at " << fmt("%.6g", base)
              << " cycles/s, above the sanity limit of " << fmt("%.6g", kSaneMaxBaseCyclesPerS)
              << " cycles/s (no snake robot's servos run a gait that fast)"
              << (o.average_option->count()
                      ? "; a lower --average-cycles-per-s or a looser limit lowers it"
                      : "")
              << "\n";
  }
}

void run_servo_timing(const TimingOptions& o, const CurveSource& source, const TrustTable& trust,
                      const TimingDesigner& head, const ServoChoice& c, double limit_deg_s,
                      io::TimingFileFormat format) {
  const ServoFeasibleDesigner servo(*source.curve.gait, c.limits, &head);
  const TimingTable table = servo_timing_table(o, c, servo, limit_deg_s, source.name, trust.sensor);
  std::string s = "timing: gait " + source.name + ", head speed at most " +
                  fmt("%.4g", limit_deg_s) + " deg/s where trusted, servo-feasible\n";
  s += "  base rate " + fmt("%.6g", table.base_cycles_per_s) + " cycles/s, cycle time " +
       fmt("%.6g", table.cycle_time_s) + " s";
  if (o.average_option->count()) {
    s += " (for an average rate of " + fmt("%.6g", o.average) + " cycles/s)";
  }
  s += "\n  trusted: " + fmt("%.4g", 100.0 * trust.trusted_fraction()) + " % of the phase, " +
       fmt("%.4g", 100.0 * table.trusted_time_share) + " % of the warped cycle's time";
  s += "\n  trusted frames per cycle at " + fmt("%.4g", o.fps) +
       " fps: " + fmt("%.4g", table.trusted_time_share * table.cycle_time_s * o.fps) + "\n";
  s += servo_summary(c, servo, table, *source.curve.gait);
  write_output(o.out, io::format_timing(table, format, o.ros2_node));
  std::cerr << s;
  warn_fast_base(o, table.base_cycles_per_s);
}

void run_timing(TimingOptions& o) {
  const double limit_deg_s = checked_speed_limit_deg_s(o);
  check_positive(o.base_option->count() ? "--cycles-per-s" : "--average-cycles-per-s",
                 o.base_option->count() ? o.base : o.average);
  check_positive("--fps", o.fps);
  check_int_option("--samples", o.samples, kMinSamples, kMaxSamples);
  const io::TimingFileFormat format = checked_output_format(o);

  const CurveSource source = load_timing_curve(o);
  const TrustTable trust = timing_trust_table(o, source);
  std::optional<TimingDesigner> designer;
  try {
    designer.emplace(source.curve, trust, limit_deg_s);
  } catch (const InputError& e) {
    throw InputError(o.trust_option->count() ? o.trust : "timing", "", e.expected());
  }
  const std::optional<ServoChoice> servo = servo_choice(o, source);
  if (servo) {
    run_servo_timing(o, source, trust, *designer, *servo, limit_deg_s, format);
    return;
  }
  const double base = base_rate(o, *designer, limit_deg_s);
  const TimingTable table =
      design_timing_table(o, *designer, base, limit_deg_s, source.name, trust.sensor);
  const std::string summary = timing_summary(o, source, trust, *designer, table, base, limit_deg_s);
  // After the output, so a failed write leaves one error line and no summary.
  write_output(o.out, io::format_timing(table, format, o.ros2_node));
  std::cerr << summary;
  warn_fast_base(o, base);
}

}  // namespace

void add_timing_command(CLI::App& app) {
  auto opt = std::make_shared<TimingOptions>();
  auto* cmd = app.add_subcommand(
      "timing", "Least-slowdown gait timing: the head turns at most V deg/s where trusted");
  add_timing_options(*cmd, *opt);
  cmd->callback([opt] { run_timing(*opt); });
}

}  // namespace gaittrust::cli
