// `curve --gait F [--samples S] [--flag-spikes] [--out F]`: the model's curve (with a speed_spike
// column under --flag-spikes, conventions.md 17); `curve --recording TRAJ
// --phase-log P [--sensor-axis +z] [--reference travel|+x|-z|...] [--reference-frames F] [--bins S]
// [--pose-rate-hz R] [--out F]`: the curve of recorded motion (conventions.md 15); `curve
// --joint-log LOG [--robot URDF] [--gait G] [--phase-log P | --period auto|S] [--series F] [--out
// F]`: what the robot did (conventions.md 19).
#include <cmath>
#include <gaittrust/bag/bag_reader.hpp>
#include <gaittrust/error.hpp>
#include <gaittrust/io/curve_csv.hpp>
#include <gaittrust/io/joint_log_curve_csv.hpp>
#include <gaittrust/io/joint_log_file.hpp>
#include <gaittrust/io/phase_log_file.hpp>
#include <gaittrust/io/recorded_curve_csv.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <gaittrust/io/urdf_robot.hpp>
#include <gaittrust/model/chain_curve.hpp>
#include <gaittrust/model/curve.hpp>
#include <gaittrust/model/curve_spikes.hpp>
#include <gaittrust/slam/joint_log_curve.hpp>
#include <gaittrust/slam/recorded_curve.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <gaittrust/text/number_format.hpp>
#include <iostream>
#include <memory>
#include <optional>

#include "cli/common.hpp"
#include "cli/joint_log_arguments.hpp"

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

struct CurveOptions {
  GaitArgument gait;
  std::string out, recording, phase_log, sensor_axis = "+z", reference = "travel";
  std::string reference_frames;  // --reference-frames: the reference axis in these poses' frame
  long long samples = kDefaultSamples, bins = kDefaultRecordedBins;
  double pose_rate_hz = 0.0;
  bool flag_spikes = false;
  // --joint-log and its options
  std::string joint_log, time_column = "auto", joint_columns, joints, period = "auto", series;
  std::string bag, joint_topic;  // or the joint log from a bag's sensor_msgs/JointState topic
  std::string robot_topic;       // the robot's URDF from the bag (std_msgs/String)
};

// The robot of a joint log: the gait's (with --gait), --robot's, or the built-in chain of as many
// joints as the log has.
// `from_urdf` says which (a URDF's joints have the names a bag's joints are mapped onto).
RobotChain curve_log_robot(const CurveOptions& o, const std::optional<Gait>& gait,
                           const JointLog& log, bool& from_urdf) {
  const int joints = log.joints;
  from_urdf = true;
  if (!o.robot_topic.empty()) {
    if (!o.gait.robot_source.empty()) {
      throw InputError("--robot-topic", "", "expected --robot-topic or --robot, not both");
    }
    // The URDF the bag carries, read by the same rules as a file's (the chain options apply).
    const std::string source = o.bag + " (topic " + o.robot_topic + ")";
    RobotChain chain = io::parse_urdf_robot(bag::read_bag_string(o.bag, o.robot_topic), source,
                                            o.gait.robot_source);
    if (gait) {
      check_joint_count(*gait, chain, source);
    }
    return chain;
  }
  if (gait) {
    const auto robot = o.gait.robot(*gait);
    from_urdf = robot != nullptr;
    return robot ? *robot : builtin_chain(gait->robot);
  }
  if (!o.gait.robot_source.empty()) {
    return io::read_urdf_robot(o.gait.robot_source.urdf, o.gait.robot_source);
  }
  from_urdf = false;
  if (joints < kMinJoints || joints > kMaxJoints) {
    throw InputError(log.source, "",
                     "expected " + std::to_string(kMinJoints) + " .. " +
                         std::to_string(kMaxJoints) + " joints, got " + std::to_string(joints) +
                         (o.bag.empty() ? " columns" : " joints"));
  }
  Robot r;
  r.joints = joints;
  return builtin_chain(r);
}

// The log of --joint-log, or of --bag's --joint-topic (its joints picked by --joints names).
JointLog load_joint_log(const CurveOptions& o, const io::JointLogColumns& columns) {
  if (!o.robot_topic.empty() && o.bag.empty()) {
    throw InputError("--robot-topic", "", "expected --bag B with --robot-topic");
  }
  if (o.bag.empty()) {
    return io::read_joint_log(o.joint_log, columns);
  }
  if (o.joint_topic.empty()) {
    throw InputError("--bag", "", "expected --joint-topic T with --bag (or --joint-log LOG)");
  }

  for (const auto& [option, given] : {std::pair{"--time-column", o.time_column != "auto"},
                                      std::pair{"--joint-columns", !o.joint_columns.empty()}}) {
    if (given) {
      throw InputError(option, "",
                       std::string("expected --joint-log with ") + option +
                           " (a bag's joints are chosen by name: --joints)");
    }
  }
  JointLog log = bag::read_bag_joint_log(o.bag, o.joint_topic);
  if (!columns.joint_names.empty()) {
    log = io::select_joints_by_name(log, columns.joint_names, "--joints");
  }
  return log;
}

void run_joint_log_curve(const CurveOptions& o) {
  check_int_option("--bins", o.bins, kMinSamples, kMaxSamples);
  JointLogCurveOptions jo;
  jo.period_s = parse_period(o.period);
  jo.bins = static_cast<int>(o.bins);
  io::JointLogColumns columns;
  columns.time_column = o.time_column;
  columns.joint_columns = o.joint_columns;
  if (!o.joints.empty()) {
    columns.joint_names = comma_list(o.joints);
  }
  // Every output is checked before any work, and none may be one of the inputs.
  if (o.series == "-") {
    throw InputError("--series", "", "expected a file (the curve goes to standard output)");
  }
  if (!o.joints.empty() && !o.joint_columns.empty()) {
    throw InputError("--joints", "", "expected --joints or --joint-columns, not both");
  }
  io::check_output_paths({{"--out", o.out}, {"--series", o.series}});
  for (const auto& [option, path] :
       {std::pair<const char*, const std::string*>{"--out", &o.out}, {"--series", &o.series}}) {
    for (const std::string* input :
         {&o.joint_log, &o.bag, &o.phase_log, &o.gait.file, &o.gait.robot_source.urdf}) {
      if (!path->empty() && *path != "-" && !input->empty() &&
          io::same_output_file(*path, *input)) {
        throw InputError(
            option, "",
            "expected a file other than the input " + *input + ": it would be overwritten");
      }
    }
  }
  JointLog log = load_joint_log(o, columns);
  std::optional<Gait> gait;
  if (o.gait.given()) {
    gait = o.gait.load();
    jo.gait = &*gait;
    jo.camera_mount = gait->robot.camera_mount;
  }
  bool from_urdf = false;
  const RobotChain chain = curve_log_robot(o, gait, log, from_urdf);
  if (!o.bag.empty() && from_urdf && columns.joint_names.empty()) {
    // A bag's joints by name onto the URDF's, in the chain's order from the head.
    std::vector<std::string> names;
    for (const auto& j : chain.joints) {
      names.push_back(j.name);
    }
    log = io::select_joints_by_name(log, names, "a joint of the robot " + chain.name);
  }
  std::optional<PhaseLog> phase_log;
  if (!o.phase_log.empty()) {
    if (o.period != "auto") {
      throw InputError("--period", "", "expected --period or --phase-log, not both");
    }
    phase_log = io::read_phase_log(o.phase_log);
    jo.phase_log = &*phase_log;
  }
  const JointLogCurve c = compute_joint_log_curve(log, chain, jo);
  io::OutputBatch outputs;
  std::string to_stdout;
  const std::string curve = io::format_joint_log_curve_csv(c);
  if (o.out.empty() || o.out == "-") {
    to_stdout = curve;
  } else {
    outputs.add(o.out, curve);
  }
  if (!o.series.empty()) {
    outputs.add(o.series, io::format_joint_log_series_csv(c));
  }
  outputs.commit();
  if (!to_stdout.empty()) {
    write_output("-", to_stdout);
  }
  // Times to the millisecond, from the log's first row and as in the log.
  auto ms = [](double s) { return io::format_number(std::round(s * 1000.0) / 1000.0); };
  const double t_first = log.time_s.front();
  const char* row_word = o.bag.empty() ? "lines " : "messages ";
  std::cerr << "curve: joint log " << log.source << ", " << log.rows() << " rows, " << log.joints
            << " joints; steady window " << ms(c.window_begin_s - t_first) << " s to "
            << ms(c.window_end_s - t_first) << " s after its first row (log time "
            << ms(c.window_begin_s) << " to " << ms(c.window_end_s) << ", " << row_word
            << log.line_of_row[c.first_row] << " to " << log.line_of_row[c.last_row] << "), period "
            << io::format_number(std::round(c.period_s * 1e5) / 1e5) << " s"
            << (jo.phase_log         ? " (from the phase log)"
                : c.period_estimated ? " (estimated)"
                                     : " (given)")
            << ", " << io::format_number(std::round(c.curve.cycles * 100.0) / 100.0) << " cycles"
            << (jo.phase_log ? std::string(", the phase from the phase log")
                : gait       ? ", phase 0 aligned to the gait's at log time " + ms(c.t0_s)
                             : std::string(", phase 0 at the window's start"))
            << "\n";
}

void add_joint_log_options(CLI::App* cmd, CurveOptions& o, std::vector<CLI::Option*>& added) {
  added.push_back(cmd->add_option(
      "--joint-log", o.joint_log,
      "Or: a joint log CSV (joint angles in radians and a time column in seconds, one row per "
      "sample): the curve of what the robot did"));
  added.push_back(cmd->add_option(
      "--bag", o.bag,
      "Or: a ROS 1 bag or an MCAP file (ROS 2) whose --joint-topic (sensor_msgs/JointState) is "
      "the joint log; joints mapped by name onto the robot's (else the first message's order)"));
  added.push_back(cmd->add_option("--joint-topic", o.joint_topic,
                                  "With --bag: the sensor_msgs/JointState topic"));
  added.push_back(cmd->add_option(
      "--robot-topic", o.robot_topic,
      "With --bag: the robot's URDF from this std_msgs/String topic (/robot_description)"));
  added.push_back(cmd->add_option("--time-column", o.time_column,
                                  "With --joint-log: auto (default), a column number or a name"));
  added.push_back(cmd->add_option("--joint-columns", o.joint_columns,
                                  "With --joint-log: the joint columns A:B (1-based, inclusive)"));
  added.push_back(cmd->add_option("--joints", o.joints,
                                  "With --joint-log: the joint columns by header name, "
                                  "NAME,NAME,... in the robot's joint order"));
  added.push_back(cmd->add_option(
      "--period", o.period,
      "With --joint-log: auto (default: from all joints together) or the gait period in s"));
  added.push_back(cmd->add_option(
      "--series", o.series,
      "With --joint-log: write time_s,phase,deviation_deg,angular_speed_deg_s per log row"));
}

// The options of a recording or a model curve that a joint log does not take.
void refuse_with_joint_log(std::initializer_list<const CLI::Option*> options) {
  for (const CLI::Option* o : options) {
    if (o->count()) {
      throw InputError(o->get_name(), "", "expected no " + o->get_name() + " with --joint-log");
    }
  }
}

// curve --recording: the recorded curve CSV (conventions.md 15).
void run_recorded_curve(const CurveOptions& opt, bool rate_given, bool reference_given) {
  RecordedCurveOptions o;
  o.sensor_axis = parse_axis("--sensor-axis", opt.sensor_axis, false);
  // With reference frames the axis is theirs: +x (a chassis' long axis) unless given.
  std::string reference = opt.reference;
  std::optional<Trajectory> frames;
  if (!opt.reference_frames.empty()) {
    if (!reference_given) {
      reference = "+x";
    } else if (reference == "travel") {
      throw InputError("--reference", "",
                       "expected an axis of the --reference-frames poses (+x, -z, ...), got "
                       "travel");
    }
    frames = io::read_trajectory_file(opt.reference_frames);
    o.reference_frames = &*frames;
  }
  if (reference != "travel") {
    o.reference_axis = parse_axis("--reference", reference, true);
  }
  check_int_option("--bins", opt.bins, kMinSamples, kMaxSamples);
  o.bins = static_cast<int>(opt.bins);
  if (rate_given) {
    check_number_option("--pose-rate-hz", opt.pose_rate_hz, 1e-6, 1e9);
  }
  Trajectory poses = io::read_trajectory_file(opt.recording);
  for (const auto& w : poses.warnings) {
    std::cerr << "gaittrust: warning: " << w << "\n";
  }
  if (!poses.stamped) {
    if (!rate_given) {
      throw InputError(opt.recording, "",
                       "expected --pose-rate-hz R for KITTI poses (they have no time stamps)");
    }
    for (auto& pose : poses.poses) {
      pose.timestamp_s /= opt.pose_rate_hz;  // the row index
    }
  } else if (rate_given) {
    throw InputError("--pose-rate-hz", "",
                     "expected no --pose-rate-hz for a TUM trajectory (it has time stamps)");
  }
  const PhaseLog log = io::read_phase_log(opt.phase_log);
  const RecordedCurve curve =
      compute_recorded_curve(poses, log, o, opt.recording, opt.reference_frames);
  write_output(opt.out, io::format_recorded_curve_csv(curve, opt.sensor_axis,
                                                      frames ? "frames:" + reference : reference));
  std::cerr << "curve: " << curve.poses_used << " poses over " << curve.cycles << " cycles at "
            << curve.cycles_per_s << " cycles/s on average\n";
}

void add_curve_command(CLI::App& app) {
  using Options = CurveOptions;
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
  auto* frames = cmd->add_option(
      "--reference-frames", opt->reference_frames,
      "With --recording: a trajectory (TUM, e.g. locomote's chassis.tum) whose frame holds the "
      "--reference axis (default then +x) at each pose's time; the speed is relative to it");
  auto* bins = cmd->add_option("--bins", opt->bins, "With --recording: phase bins (default 100)");
  auto* rate = cmd->add_option("--pose-rate-hz", opt->pose_rate_hz,
                               "With a KITTI recording: poses per second (row k at k / R s)");
  auto* spikes = cmd->add_flag(
      "--flag-spikes", opt->flag_spikes,
      "With --gait: a fourth column speed_spike, 1 where the speed is an artefact of the chassis' "
      "axes (a flip of the long axis), else 0");
  std::vector<CLI::Option*> log_options;
  add_joint_log_options(cmd, *opt, log_options);
  CLI::Option* joint_log = log_options[0];
  CLI::Option* bag = log_options[1];
  joint_log->excludes(r);
  joint_log->excludes(bag);
  bag->excludes(r);
  for (CLI::Option* o : log_options) {
    o->excludes(samples);
  }
  cmd->add_option("--out", opt->out, "Output file (default: standard output)");
  opt->gait.file_option->excludes(r);
  opt->gait.preset_option->excludes(r);
  for (CLI::Option* o : opt->gait.robot_options) {
    o->excludes(r);  // a recording has no robot model
  }
  cmd->callback(
      [opt, samples, r, p, axis, ref, frames, bins, rate, spikes, joint_log, bag, log_options] {
        if (joint_log->count() || bag->count()) {
          refuse_with_joint_log({axis, ref, frames, rate, spikes});
          run_joint_log_curve(*opt);
          return;
        }
        for (std::size_t k = 2; k < log_options.size(); ++k) {
          if (log_options[k]->count()) {
            const bool bag_only = k < 4;  // --joint-topic, --robot-topic
            throw InputError(
                log_options[k]->get_name(), "",
                std::string(bag_only ? "expected --bag B with " : "expected --joint-log with ") +
                    log_options[k]->get_name());
          }
        }
        if (!r->count()) {
          if (!opt->gait.given()) {
            throw InputError("curve", "",
                             "expected --gait F, --preset NAME, --recording F --phase-log P or "
                             "--joint-log LOG");
          }
          for (const CLI::Option* o : {p, axis, ref, frames, bins, rate}) {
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
        run_recorded_curve(*opt, rate->count() > 0, ref->count() > 0);
      });
}

}  // namespace gaittrust::cli
