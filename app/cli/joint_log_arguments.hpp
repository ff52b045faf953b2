#pragma once
// The joint-log options that `curve --joint-log` and `gait fit` share (cli.md): which columns are
// time and joints, the period, and how they are checked.
#include <CLI/CLI.hpp>
#include <gaittrust/io/joint_log_file.hpp>
#include <gaittrust/model/robot_chain.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <optional>
#include <string>
#include <vector>

namespace gaittrust::cli {

struct JointLogArguments {
  std::string joint_log, time_column = "auto", joint_columns, joints, period = "auto";
  // The column choice; InputError naming --joints when both --joints and --joint-columns are set.
  io::JointLogColumns columns() const;
};

// "auto" (none) or a period in seconds in (0.001, 10000); else InputError naming --period.
std::optional<double> parse_period(const std::string& text);
// "a,b,c" split at commas (empty parts kept).
std::vector<std::string> comma_list(const std::string& text);

// Adds --joint-log (help `log_help`), --time-column, --joint-columns, --joints and --period, in
// that order, to `added`.
void add_joint_log_arguments(CLI::App* cmd, JointLogArguments& a, const std::string& log_help,
                             std::vector<CLI::Option*>& added);

struct GaitArgument;

// The robot a joint log was recorded on: `gait`'s (its URDF or built-in chain, through
// `robot_arg`'s options), else `robot_arg`'s --robot URDF, else the built-in chain of the log's
// `joints` (InputError naming `log_path` outside 2 .. 256, or naming a robot option given without
// --robot).
RobotChain joint_log_robot(const GaitArgument& robot_arg, const Gait* gait, int joints,
                           const std::string& log_path);

// The one check of a command's outputs before any work (io::check_output_paths), and that none of
// them is one of `inputs` (InputError naming the option: it would be overwritten).
void check_outputs_are_not_inputs(const std::vector<io::NamedOutput>& outputs,
                                  const std::vector<const std::string*>& inputs);

}  // namespace gaittrust::cli
