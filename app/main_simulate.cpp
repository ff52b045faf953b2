// gaittrust-simulate (also run as `gaittrust simulate`): the simulated Kinect experiment
// (docs/experiment.md). A program of its own so that the other commands do not load VTK and OpenCV.
//   gaittrust simulate --gait F (--trust F | --threshold-deg T) [--direction forward|sideways]
//     [--speed-m-s V] [--duration S] [--fps F] [--scene F] [--seed N] [--save-frames] --out DIR
//     [--motion constant|stride|physics] [--stride-m M] [--timing F] [locomote's physics options]
#include <cstdio>
#include <cstdlib>
#include <gaittrust/error.hpp>
#include <gaittrust/io/scene_file.hpp>
#include <gaittrust/io/timing_file.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/model/chain_curve.hpp>
#include <gaittrust/model/curve.hpp>
#include <gaittrust/physics/locomotion_files.hpp>
#include <gaittrust/sim/simulation_folder.hpp>
#include <gaittrust/text/number_format.hpp>
#include <gaittrust/text/output_path.hpp>

#include "cli/common.hpp"
#include "cli/locomotion_options.hpp"
#include "sim/frame_schedule.hpp"
#include "sim/simulation.hpp"

namespace {

using namespace gaittrust;

struct SimulateOptions {
  cli::GaitArgument gait;
  std::string trust, direction, scene, out, size = "640x480";
  std::string motion = "constant", timing;
  double stride_m = kDefaultStride_m;
  double threshold_deg = 0, speed = 0.05, duration = 20.0, fps = 30.0, exposure = 1.0 / 60.0;
  double dwell = 1.0, cycles_per_s = 0.0;
  long long seed = 1, subframes = 5;
  bool save_frames = false;
  CLI::Option *trust_option = nullptr, *threshold_option = nullptr, *speed_option = nullptr;
  CLI::Option *stride_option = nullptr, *timing_option = nullptr, *cycles_option = nullptr;
  CLI::Option *direction_option = nullptr, *dwell_option = nullptr;
  cli::PhysicsOptions physics;  // with --motion physics
};

void add_simulate_options(CLI::App& app, SimulateOptions& opt) {
  cli::add_gait_argument(&app, opt.gait);
  opt.trust_option = app.add_option("--trust", opt.trust, "Trust table (JSON, CSV or YAML)");
  opt.threshold_option =
      app.add_option("--threshold-deg", opt.threshold_deg, "Or: trust where deviation < T deg");
  opt.trust_option->excludes(opt.threshold_option);
  opt.direction_option = app.add_option(
      "--direction", opt.direction,
      "forward or sideways (default: sideways for a gait named sidewind*, else forward)");
  opt.speed_option = app.add_option("--speed-m-s", opt.speed, "Chassis speed (default 0.05 m/s)");
  app.add_option("--motion", opt.motion,
                 "constant (default): the chassis moves at --speed-m-s whatever the phase does; "
                 "stride: it moves --stride-m per cycle of phase progress; physics: the "
                 "camera rides the head of a MuJoCo run of the gait (locomote's options)");
  opt.stride_option = app.add_option("--stride-m", opt.stride_m,
                                     "With --motion stride: metres per cycle (default 0.05, so a "
                                     "preset at its own 1 cycle/s moves 5 cm/s)");
  opt.speed_option->excludes(opt.stride_option);
  opt.timing_option = app.add_option("--timing", opt.timing,
                                     "Timing table (gaittrust timing, JSON or CSV): the phase "
                                     "follows its knots in time, cycle after cycle");
  app.add_option("--duration", opt.duration, "Seconds of motion (default 20)");
  app.add_option("--fps", opt.fps, "Camera frames per second (default 30)");
  app.add_option("--scene", opt.scene, "Scene file (default: the built-in lab, assets/scenes)");
  app.add_option("--seed", opt.seed, "Noise seed (default 1); the same seed gives the same output");
  app.add_flag("--save-frames", opt.save_frames, "Also write the RGB and depth images");
  app.add_option("--out", opt.out, "Output folder")->required();
  app.add_option("--size", opt.size, "640x480 (default) or 320x240");
  app.add_option("--exposure-s", opt.exposure, "Exposure for motion blur (default 1/60 s)");
  app.add_option("--subframes", opt.subframes, "Renders averaged per frame (default 5, odd)");
  opt.dwell_option =
      app.add_option("--dwell", opt.dwell, "Dwell factor: the phase slows this much where G > 0");
  opt.cycles_option = app.add_option("--cycles-per-s", opt.cycles_per_s,
                                     "Gait cycles per second (default: the gait file's temporal "
                                     "frequency); the trust table depends only on the phase");
  opt.timing_option->excludes(opt.dwell_option)->excludes(opt.cycles_option);
  cli::add_physics_options(&app, opt.physics);
}

// --motion physics takes locomote's options and none of the pseudo motion model's; the others
// take no physics option.
void check_physics_motion(const SimulateOptions& opt) {
  if (opt.motion != "physics") {
    for (const CLI::Option* option : opt.physics.all) {
      if (option->count()) {
        throw InputError(option->get_name(), "",
                         "expected --motion physics with " + option->get_name());
      }
    }
    return;
  }
  for (const CLI::Option* option : {opt.speed_option, opt.dwell_option, opt.direction_option}) {
    if (option->count()) {
      throw InputError(option->get_name(), "",
                       "expected no " + option->get_name() +
                           " with --motion physics (the body's own motion moves the camera)");
    }
  }
  if (physics::mujoco_version() == "none") {
    throw InputError("--motion", "",
                     "expected a gaittrust built with physics for --motion physics; this one was "
                     "built without MuJoCo (GAITTRUST_BUILD_PHYSICS, libmujoco-dev)");
  }
}

// Every number where it is read, then the output folder, before any file is read or any frame
// rendered.
void check_simulate_options(const SimulateOptions& opt) {
  if (!opt.trust_option->count() && !opt.threshold_option->count()) {
    throw InputError("simulate", "", "expected --trust F or --threshold-deg T");
  }
  if (!opt.gait.given()) {
    throw InputError("--gait", "", "expected --gait F or --preset NAME");
  }
  const auto check_range = [](const char* option, double v, SettingRange r) {
    cli::check_number_option(option, v, r.lo, r.hi);
  };
  if (opt.cycles_option->count()) {
    cli::check_number_option("--cycles-per-s", opt.cycles_per_s, 0.001, 20.0);
  }
  if (opt.threshold_option->count()) {
    cli::check_number_option("--threshold-deg", opt.threshold_deg, 0.0, 180.0);
  }
  check_range("--speed-m-s", opt.speed, kSimulationSpeed_m_s);
  if (opt.motion != "constant" && opt.motion != "stride" && opt.motion != "physics") {
    throw InputError("--motion", "",
                     "expected constant, stride or physics, got '" + opt.motion + "'");
  }
  check_physics_motion(opt);
  if (opt.motion == "stride" && opt.speed_option->count()) {
    throw InputError("--speed-m-s", "",
                     "expected no --speed-m-s with --motion stride (the speed follows the "
                     "phase: give --stride-m)");
  }
  if (opt.motion != "stride" && opt.stride_option->count()) {
    throw InputError("--stride-m", "", "expected --motion stride with --stride-m");
  }
  check_range("--stride-m", opt.stride_m, kSimulationStride_m);
  check_range("--duration", opt.duration, kSimulationDuration_s);
  check_range("--fps", opt.fps, kSimulationFps);
  check_range("--exposure-s", opt.exposure, kSimulationExposure_s);
  check_range("--dwell", opt.dwell, kSimulationDwellFactor);
  cli::check_int_option("--seed", opt.seed, 0, 4294967295LL);
  cli::check_int_option("--subframes", opt.subframes, 1, 33);
  if (opt.subframes % 2 == 0) {
    throw InputError("--subframes", "", "expected an odd number (the middle one gives the depth)");
  }
  if (sim::FrameSchedule(opt.duration, opt.fps, opt.exposure, 1).frames() < 1) {
    throw InputError("--duration", "",
                     "expected at least one frame, got none from " +
                         io::format_number(opt.duration) + " s at " + io::format_number(opt.fps) +
                         " fps");
  }
  if (opt.size != "640x480" && opt.size != "320x240") {
    throw InputError("--size", "", "expected 640x480 or 320x240, got '" + opt.size + "'");
  }
  if (!opt.direction.empty() && opt.direction != "forward" && opt.direction != "sideways") {
    throw InputError("--direction", "",
                     "expected forward or sideways, got '" + opt.direction + "'");
  }
  check_simulation_output(opt.out);
}

// --motion physics: the gait (at --cycles-per-s or along --timing, as locomote drives it) run on
// MuJoCo for the whole run and the exposure of its last frame, sampled at every step; the camera
// rides the head's path, the trust reads the commanded phase.
void add_physical_path(const SimulateOptions& opt, sim::SimulationOptions& o) {
  const Gait gait = opt.gait.load();
  const RobotChain chain = o.robot ? *o.robot : builtin_chain(gait.robot);
  const physics::GaitDrive drive =
      opt.timing_option->count()
          ? cli::timing_drive_option(gait, opt.timing)
          : cli::gait_drive_option(
                gait, opt.cycles_option->count() ? std::optional(opt.cycles_per_s) : std::nullopt,
                opt.gait.file.empty() ? "--preset" : opt.gait.file);
  cli::PhysicsOptions physics = opt.physics;
  physics.settings.duration_s = opt.duration + opt.exposure;
  physics.settings.sample_period_s = physics.settings.dt_s;
  cli::apply_physics_options(physics, chain, &gait, opt.seed);
  const physics::LocomotionRun run = physics::run_locomotion(chain, drive.joints, physics.settings,
                                                             gait.robot.camera_mount.rotation());
  for (const std::string& w : run.warnings) {
    std::fprintf(stderr, "gaittrust simulate: warning: %s\n", w.c_str());
  }
  physics::RunDescription description;
  description.robot = chain.name;
  description.gait = gait.name;
  description.drive = drive.name;
  description.cycles_per_s = 1.0 / drive.cycle_s;
  description.duration_s = physics.settings.duration_s;
  const auto files = physics::locomotion_files(run, chain, physics.settings, description);
  o.locomotion_report_json = files.at("report.json");
  o.chassis_tum = files.at("chassis.tum");
  o.physical_path =
      std::make_shared<const sim::SampledCameraPath>(run.time_s, run.camera, drive.phase);
  const double direction_rad = run.metrics.direction_deg * 3.14159265358979323846 / 180.0;
  o.physical_direction = std::abs(std::sin(direction_rad)) > std::sqrt(0.5)
                             ? MotionDirection::sideways
                             : MotionDirection::forward;
}

// The run's settings with its inputs read: gait, trust table, timing table and scene.
sim::SimulationOptions simulation_options(const SimulateOptions& opt) {
  sim::SimulationOptions o;
  o.gait = opt.gait.load();
  o.robot = opt.gait.robot(o.gait);
  if (opt.cycles_option->count()) {
    o.gait.temporal_freq_rad_s = 2.0 * 3.14159265358979323846 * opt.cycles_per_s;
  }
  if (opt.trust_option->count()) {
    o.trust = io::read_trust_file(opt.trust);
  } else {
    TrustRule rule;
    rule.kind = TrustRuleKind::threshold;
    rule.threshold_deg = opt.threshold_deg;
    o.trust = make_trust_table(compute_curve(o.gait, o.robot, rule.samples), rule, o.gait.name);
  }
  const std::string dir = opt.direction.empty()
                              ? (o.gait.name.rfind("sidewind", 0) == 0 ? "sideways" : "forward")
                              : opt.direction;
  o.direction = dir == "forward" ? MotionDirection::forward : MotionDirection::sideways;
  o.width = opt.size == "640x480" ? 640 : 320;
  o.height = opt.size == "640x480" ? 480 : 240;
  o.speed_m_s = opt.speed;
  o.duration_s = opt.duration;
  o.fps = opt.fps;
  o.exposure_s = opt.exposure;
  o.blur_subframes = static_cast<int>(opt.subframes);
  o.dwell_factor = opt.dwell;
  o.motion = opt.motion == "stride"    ? MotionKind::stride
             : opt.motion == "physics" ? MotionKind::physics
                                       : MotionKind::constant;
  o.stride_m = opt.stride_m;
  if (opt.timing_option->count()) {
    o.timing = io::read_timing_file(opt.timing);
    if (!o.timing->gait.empty() && o.timing->gait != o.gait.name) {
      std::fprintf(
          stderr,
          "gaittrust simulate: warning: %s is a timing table of gait '%s', the gait is '%s'\n",
          opt.timing.c_str(), o.timing->gait.c_str(), o.gait.name.c_str());
    }
  }
  o.seed = static_cast<unsigned>(opt.seed);
  o.scene = opt.scene.empty() ? default_scene() : io::read_scene_file(opt.scene);
  if (o.motion == MotionKind::physics) {
    add_physical_path(opt, o);
  }
  o.save_frames = opt.save_frames;
  o.out_dir = opt.out;
  return o;
}

void run_simulate(const SimulateOptions& opt) {
  check_simulate_options(opt);
  const sim::SimulationOptions o = simulation_options(opt);
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) {
    throw InputError("simulate", "",
                     "expected an X display: the Kinect is rendered with VTK, which needs one "
                     "(run under xvfb-run -a)");
  }
  cli::ProgressBar bar("simulate");
  sim::run_simulation(o, [&](long long done, long long total) { bar.update(done, total); });
  std::fprintf(stderr, "gaittrust simulate: wrote %s/report.json\n",
               io::normalize_output_path(opt.out).c_str());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"gaittrust simulate: the simulated Kinect experiment (docs/experiment.md)"};
  app.name("gaittrust simulate");
  SimulateOptions opt;
  add_simulate_options(app, opt);
  return cli::run_with_exit_codes(app, "gaittrust simulate", [&] {
    app.parse(argc, argv);
    run_simulate(opt);
  });
}
