#include "cli/joint_log_arguments.hpp"

#include <gaittrust/error.hpp>
#include <gaittrust/io/urdf_robot.hpp>

#include "cli/common.hpp"

namespace gaittrust::cli {

std::optional<double> parse_period(const std::string& text) {
  if (text == "auto") {
    return std::nullopt;
  }
  double p = 0.0;
  try {
    std::size_t used = 0;
    p = std::stod(text, &used);
    if (used != text.size()) {
      p = -1.0;
    }
  } catch (const std::exception&) {
    p = -1.0;
  }
  if (!(p > 1e-3 && p < 1e4)) {
    throw InputError("--period", "",
                     "expected auto or seconds in (0.001, 10000), got '" + text + "'");
  }
  return p;
}

std::vector<std::string> comma_list(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const auto comma = text.find(',', start);
    out.push_back(
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) {
      break;
    }
    start = comma + 1;
  }
  return out;
}

io::JointLogColumns JointLogArguments::columns() const {
  if (!joints.empty() && !joint_columns.empty()) {
    throw InputError("--joints", "", "expected --joints or --joint-columns, not both");
  }
  io::JointLogColumns c;
  c.time_column = time_column;
  c.joint_columns = joint_columns;
  if (!joints.empty()) {
    c.joint_names = comma_list(joints);
  }
  return c;
}

void add_joint_log_arguments(CLI::App* cmd, JointLogArguments& a, const std::string& log_help,
                             std::vector<CLI::Option*>& added) {
  added.push_back(cmd->add_option("--joint-log", a.joint_log, log_help));
  added.push_back(cmd->add_option("--time-column", a.time_column,
                                  "With --joint-log: auto (default), a column number or a name"));
  added.push_back(cmd->add_option("--joint-columns", a.joint_columns,
                                  "With --joint-log: the joint columns A:B (1-based, inclusive)"));
  added.push_back(cmd->add_option("--joints", a.joints,
                                  "With --joint-log: the joint columns by header name, "
                                  "NAME,NAME,... in the robot's joint order"));
  added.push_back(cmd->add_option(
      "--period", a.period,
      "With --joint-log: auto (default: from all joints together) or the gait period in s"));
}

RobotChain joint_log_robot(const GaitArgument& robot_arg, const Gait* gait, int joints,
                           const std::string& log_path) {
  if (gait) {
    const auto robot = robot_arg.robot(*gait);
    return robot ? *robot : builtin_chain(gait->robot);
  }
  if (!robot_arg.robot_source.empty()) {
    return io::read_urdf_robot(robot_arg.robot_source.urdf, robot_arg.robot_source);
  }
  for (const CLI::Option* opt : robot_arg.robot_options) {
    if (opt->count() > 0) {
      throw InputError(opt->get_name(), "", "expected --robot FILE.urdf with " + opt->get_name());
    }
  }
  if (joints < kMinJoints || joints > kMaxJoints) {
    throw InputError(log_path, "",
                     "expected " + std::to_string(kMinJoints) + " .. " +
                         std::to_string(kMaxJoints) + " joint columns, got " +
                         std::to_string(joints));
  }
  Robot r;
  r.joints = joints;
  return builtin_chain(r);
}

void check_outputs_are_not_inputs(const std::vector<io::NamedOutput>& outputs,
                                  const std::vector<const std::string*>& inputs) {
  io::check_output_paths(outputs);
  for (const io::NamedOutput& out : outputs) {
    for (const std::string* input : inputs) {
      if (!out.path.empty() && out.path != "-" && !input->empty() &&
          io::same_output_file(out.path, *input)) {
        throw InputError(
            out.option, "",
            "expected a file other than the input " + *input + ": it would be overwritten");
      }
    }
  }
}

}  // namespace gaittrust::cli
