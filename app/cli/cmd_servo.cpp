// `servo fit --commands CMD_LOG --states STATE_LOG [--per-joint] --out servo.json`: the servo
// model (delay, lag, speed limit; one for all joints, and with --per-joint one per joint too) that
// takes a robot's commands to its measured joints (docs/physics.md "Servos from logs");
// `locomote --servo` uses it.
#include <gaittrust/io/joint_log_file.hpp>
#include <gaittrust/physics/servo_model.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <gaittrust/text/number_format.hpp>
#include <iostream>
#include <memory>
#include <vector>

#include "cli/common.hpp"

namespace gaittrust::cli {

void add_servo_command(CLI::App& app) {
  auto* servo = app.add_subcommand("servo", "Servo models from a robot's logs");
  servo->require_subcommand(1);
  struct Options {
    std::string commands, states, out;
    bool per_joint = false;
  };
  auto opt = std::make_shared<Options>();
  auto* fit = servo->add_subcommand(
      "fit", "The servo model (delay, lag, speed limit) from commands and measured joint states");
  fit->add_option("--commands", opt->commands, "Joint log of the commands (CSV)")->required();
  fit->add_option("--states", opt->states, "Joint log of the measured joint states (CSV)")
      ->required();
  fit->add_option("--out", opt->out, "servo.json (default: standard output)");
  fit->add_flag("--per-joint", opt->per_joint,
                "Also a model per joint (each joint's column fitted alone); locomote --servo "
                "drives each joint by its own");
  fit->callback([opt] {
    if (!opt->out.empty() && opt->out != "-") {
      io::check_output_paths({{"--out", opt->out}});
    }
    const JointLog commands = io::read_joint_log(opt->commands, io::JointLogColumns{});
    const JointLog states = io::read_joint_log(opt->states, io::JointLogColumns{});
    const physics::ServoFit f = physics::fit_servo(commands, states);
    const std::vector<physics::ServoFit> joints =
        opt->per_joint ? physics::fit_servo_per_joint(commands, states)
                       : std::vector<physics::ServoFit>{};
    write_output(opt->out, physics::format_servo(f, opt->commands, opt->states, joints));
    std::cerr << "servo fit: delay " << io::format_number(f.model.delay_s) << " s, time constant "
              << io::format_number(f.model.time_constant_s) << " s, speed limit "
              << (std::isfinite(f.model.max_speed_rad_s)
                      ? io::format_number(f.model.max_speed_rad_s)
                      : std::string("none"))
              << " rad/s; RMS " << io::format_number(f.rms_rad)
              << " rad (the commands themselves: " << io::format_number(f.ideal_rms_rad) << ")\n";
    for (std::size_t j = 0; j < joints.size(); ++j) {
      const physics::ServoModel& m = joints[j].model;
      std::cerr << "  joint " << j << ": delay " << io::format_number(m.delay_s)
                << " s, time constant " << io::format_number(m.time_constant_s)
                << " s, speed limit "
                << (std::isfinite(m.max_speed_rad_s) ? io::format_number(m.max_speed_rad_s)
                                                     : std::string("none"))
                << " rad/s; RMS " << io::format_number(joints[j].rms_rad) << " rad\n";
    }
  });
}

}  // namespace gaittrust::cli
