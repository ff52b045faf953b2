// `robot urdf (--gait F | --preset NAME) [--out F.urdf]`: the built-in chain the gait runs on,
// written as URDF (conventions.md 18), so labs and other tools (MuJoCo, ROS) see the same robot.
#include <gaittrust/error.hpp>
#include <gaittrust/io/builtin_urdf.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <memory>

#include "cli/common.hpp"

namespace gaittrust::cli {

void add_robot_command(CLI::App& app) {
  auto* robot = app.add_subcommand("robot", "Robot descriptions: urdf");
  robot->require_subcommand(1);
  struct Options {
    GaitArgument gait;
    std::string out;
  };
  auto o = std::make_shared<Options>();
  auto* urdf = robot->add_subcommand(
      "urdf", "The built-in chain of the gait's robot as URDF (module mass, radius, limits)");
  add_gait_argument(urdf, o->gait, "Gait file (*.gait.json) whose robot is written",
                    RobotOptions::none);
  urdf->add_option("--out", o->out, "URDF file to write (default: standard output)");
  urdf->callback([o] {
    if (!o->out.empty() && o->out != "-") {
      io::check_output_paths({{"--out", o->out}});
      if (!o->gait.file.empty() && io::same_output_file(o->out, o->gait.file)) {
        throw InputError("--out", "", "expected a file other than the input " + o->gait.file);
      }
    }
    const Gait gait = o->gait.load();
    const std::string source = o->gait.file.empty() ? "--preset " + o->gait.preset : o->gait.file;
    write_output(o->out, io::format_builtin_urdf(gait, source));
  });
}

}  // namespace gaittrust::cli
