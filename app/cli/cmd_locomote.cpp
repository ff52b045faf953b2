// `locomote (--gait G [--timing T] | --commands LOG) [--robot URDF] [--cycles N | --duration S]
//  [--cycles-per-s R] [--ground G] [--friction MU] [--friction-ratio R] [--servo-kp KP]
//  [--servo-kd KD] [--max-joint-speed W] [--max-joint-torque NM] [--module-radius-m R]
//  [--module-mass-kg M] [--dt S] [--seed N] --out DIR`: the gait on MuJoCo (docs/physics.md).
#include <cmath>
#include <filesystem>
#include <gaittrust/error.hpp>
#include <gaittrust/io/joint_log_file.hpp>
#include <gaittrust/io/urdf_robot.hpp>
#include <gaittrust/physics/body_points.hpp>
#include <gaittrust/physics/locomotion.hpp>
#include <gaittrust/physics/locomotion_files.hpp>
#include <gaittrust/render/locomotion_figure.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <gaittrust/text/number_format.hpp>
#include <iostream>
#include <memory>
#include <optional>

#include "cli/common.hpp"
#include "cli/locomotion_options.hpp"

namespace gaittrust::cli {

namespace {

struct LocomoteOptions {
  GaitArgument gait;
  std::string timing, commands, out, render;
  double cycles = 4.0, duration_s = 0.0, cycles_per_s = 0.0;
  long long seed = 0;
  PhysicsOptions physics;
  CLI::Option *timing_option = nullptr, *commands_option = nullptr, *cycles_option = nullptr;
  CLI::Option *duration_option = nullptr, *rate_option = nullptr;
};

void add_locomote_options(CLI::App* cmd, LocomoteOptions& o) {
  add_gait_argument(cmd, o.gait);
  o.timing_option = cmd->add_option("--timing", o.timing,
                                    "A timing table: the phase follows it (as simulate --timing)");
  o.commands_option = cmd->add_option("--commands", o.commands,
                                      "Or: a joint log (CSV, formats.md) of commands to replay");
  o.commands_option->excludes(o.gait.file_option)->excludes(o.gait.preset_option);
  o.commands_option->excludes(o.timing_option);
  o.cycles_option = cmd->add_option("--cycles", o.cycles, "Gait cycles to simulate (default 4)");
  o.duration_option = cmd->add_option("--duration", o.duration_s, "Or: seconds to simulate");
  o.cycles_option->excludes(o.duration_option);
  o.rate_option = cmd->add_option("--cycles-per-s", o.cycles_per_s,
                                  "Gait cycles per second (default: the gait's own; with "
                                  "--commands: what one cycle of the log is, default 1)");
  o.rate_option->excludes(o.timing_option);
  add_physics_options(cmd, o.physics);
  cmd->add_option("--seed", o.seed, "Seed of the bumps (default 0)");
  cmd->add_option("--render", o.render,
                  "A figure (.png): the body at 4 phases of the last cycle over the chassis' path");
  cmd->add_option("--out", o.out, "Output folder (made when missing)")->required();
}

// The log's commands, linear between rows, held before the first and after the last.
physics::GaitDrive commands_drive(const LocomoteOptions& o, const JointLog& log) {
  auto shared = std::make_shared<const JointLog>(log);
  physics::GaitDrive d;
  const double rate = o.rate_option->count() ? o.cycles_per_s : 1.0;
  check_number_option("--cycles-per-s", rate, 1e-3, 20.0);
  d.cycle_s = 1.0 / rate;
  d.name = "commands " + o.commands;
  d.joints.command = [shared](double t, std::span<double> a) {
    const std::vector<double>& time = shared->time_s;
    const double at = time.front() + t;
    const auto upper = std::upper_bound(time.begin(), time.end(), at);
    const std::size_t i =
        upper == time.begin() ? 0 : static_cast<std::size_t>(upper - time.begin()) - 1;
    const std::size_t k = std::min(i + 1, time.size() - 1);
    const double w = k == i ? 0.0 : std::clamp((at - time[i]) / (time[k] - time[i]), 0.0, 1.0);
    for (std::size_t j = 0; j < a.size(); ++j) {
      a[j] = (1.0 - w) * shared->row(i)[j] + w * shared->row(k)[j];
    }
  };
  d.joints.cycles = [rate](double t) { return rate * t; };
  d.phase = [rate](double t) { return wrap_phase(rate * t); };
  d.joints.phase = d.phase;
  return d;
}

RobotChain commands_robot(const LocomoteOptions& o, int joints) {
  if (!o.gait.robot_source.empty()) {
    RobotChain chain = io::read_urdf_robot(o.gait.robot_source.urdf, o.gait.robot_source);
    if (chain.joint_count() != joints) {
      throw InputError(o.commands, "",
                       "expected as many joint columns as " + o.gait.robot_source.urdf +
                           " has movable joints (" + std::to_string(chain.joint_count()) +
                           "), got " + std::to_string(joints));
    }
    return chain;
  }
  if (joints < kMinJoints || joints > kMaxJoints) {
    throw InputError(o.commands, "",
                     "expected 2 .. 256 joint columns, got " + std::to_string(joints));
  }
  Robot r;
  r.joints = joints;
  return builtin_chain(r);
}

// The figure of --render: the chassis' path and the body at 0, 1/4, 1/2 and 3/4 of the last cycle
// (the samples nearest them; a run shorter than a cycle: of the whole run), each labelled with the
// drive's own phase there.
render::LocomotionFigureInput locomotion_figure(const physics::LocomotionRun& run,
                                                const RobotChain& chain, double radius_m,
                                                const std::string& title) {
  render::LocomotionFigureInput in;
  in.title = title;
  in.body_radius_m = radius_m;
  for (const Eigen::Isometry3d& c : run.chassis) {
    in.path.push_back({c.translation().x(), c.translation().y()});
  }
  const double end = run.cycles.back(), begin = std::max(run.cycles.front(), end - 1.0);
  const auto first = std::lower_bound(run.cycles.begin(), run.cycles.end(), begin);
  in.last_cycle_begin = static_cast<std::size_t>(first - run.cycles.begin());
  for (int k = 0; k < 4; ++k) {
    const double want = begin + 0.25 * k * (end - begin);
    std::size_t best = in.last_cycle_begin;
    for (std::size_t i = in.last_cycle_begin; i < run.cycles.size(); ++i) {
      if (std::abs(run.cycles[i] - want) < std::abs(run.cycles[best] - want)) {
        best = i;
      }
    }
    render::LocomotionFigureBody body;
    const double phase = run.phase[best];
    body.label = "phase " + io::format_number(std::round(phase * 100.0) / 100.0) +
                 " (t = " + io::format_number(std::round(run.time_s[best] * 100.0) / 100.0) + " s)";
    for (const Eigen::Vector3d& p : physics::body_points(chain, run, best)) {
      body.points.push_back({p.x(), p.y()});
    }
    in.bodies.push_back(std::move(body));
  }
  return in;
}

void run_locomote(LocomoteOptions& o) {
  if (!o.commands_option->count() && !o.gait.given()) {
    throw InputError("locomote", "", "expected --gait F, --preset NAME or --commands LOG");
  }
  check_out_folder(
      o.out, {"chassis.tum", "head.tum", "joints.csv", "commands.csv", "phase.csv", "report.json"});
  if (!o.render.empty()) {
    check_png_output("--render", o.render);
  }
  std::optional<Gait> gait;
  std::optional<RobotChain> chain;
  physics::GaitDrive drive;
  physics::RunDescription description;
  if (o.commands_option->count()) {
    const JointLog log = io::read_joint_log(o.commands, io::JointLogColumns{});
    chain = commands_robot(o, log.joints);
    drive = commands_drive(o, log);
    o.physics.settings.duration_s = log.time_s.back() - log.time_s.front();
  } else {
    gait = o.gait.load();
    const auto robot = o.gait.robot(*gait);
    chain = robot ? *robot : builtin_chain(gait->robot);
    drive = o.timing_option->count()
                ? timing_drive_option(*gait, o.timing)
                : gait_drive_option(
                      *gait, o.rate_option->count() ? std::optional(o.cycles_per_s) : std::nullopt,
                      o.gait.file.empty() ? "--preset" : o.gait.file);
    description.gait = gait->name;
  }
  if (o.cycles_option->count() || !o.commands_option->count()) {
    check_number_option("--cycles", o.cycles, 1e-3, 1e4);
    o.physics.settings.duration_s = o.cycles * drive.cycle_s;
  }
  if (o.duration_option->count()) {
    o.physics.settings.duration_s = o.duration_s;
  }
  apply_physics_options(o.physics, *chain, gait ? &*gait : nullptr, o.seed);
  description.robot = chain->name;
  description.drive = drive.name;
  description.cycles_per_s = 1.0 / drive.cycle_s;
  description.duration_s = o.physics.settings.duration_s;
  const Eigen::Matrix3d mount =
      gait ? gait->robot.camera_mount.rotation() : Eigen::Matrix3d::Identity();
  const physics::LocomotionRun run =
      physics::run_locomotion(*chain, drive.joints, o.physics.settings, mount);
  for (const std::string& w : run.warnings) {
    std::cerr << "gaittrust: warning: " << w << "\n";
  }
  std::filesystem::create_directory(o.out);
  io::OutputBatch batch;
  for (const auto& [name, content] :
       physics::locomotion_files(run, *chain, o.physics.settings, description)) {
    batch.add((std::filesystem::path(o.out) / name).string(), content);
  }
  const physics::LocomotionMetrics& m = run.metrics;
  std::vector<unsigned char> png;
  if (!o.render.empty()) {
    const std::string title =
        "locomote: " + (gait ? gait->name : drive.name) + ", " +
        io::format_number(std::round(m.distance_m_per_cycle * 1000.0) / 1000.0) +
        " m per cycle at " + io::format_number(std::round(m.direction_deg)) +
        " deg to the long axis; the body over the last cycle";
    png = render::encode_png(render::render_locomotion_figure(
        locomotion_figure(run, *chain, o.physics.settings.module_radius_m, title)));
    if (o.render != "-") {
      batch.add(o.render, std::string(png.begin(), png.end()));
    }
  }
  batch.commit();
  if (o.render == "-") {
    write_png_output(o.render, png);
  }
  std::cerr << "locomote: " << io::format_number(m.distance_m_per_cycle)
            << " m per cycle, direction " << io::format_number(m.direction_deg)
            << " deg, realtime x" << io::format_number(std::round(run.realtime_factor())) << "\n";
}

}  // namespace

void add_locomote_command(CLI::App& app) {
  auto opt = std::make_shared<LocomoteOptions>();
  auto* cmd = app.add_subcommand(
      "locomote",
      "The gait on MuJoCo physics: chassis, camera, joints and a report (docs/physics.md)");
  add_locomote_options(cmd, *opt);
  cmd->callback([opt] { run_locomote(*opt); });
}

}  // namespace gaittrust::cli
