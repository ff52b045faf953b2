#pragma once
// The files `gaittrust locomote` writes into its folder (docs/physics.md, formats.md): the
// chassis and camera as TUM, joints and commands as joint logs, the phase log, the report.
#include <gaittrust/model/robot_chain.hpp>
#include <gaittrust/physics/locomotion.hpp>
#include <map>
#include <string>

namespace gaittrust::physics {

// What the report states about the run besides its numbers.
struct RunDescription {
  std::string robot, gait, drive;  // drive: "gait", "timing F", "commands F"
  double cycles_per_s = 0.0;
  double duration_s = 0.0;
};

// File name -> content: chassis.tum, head.tum, joints.csv, commands.csv, phase.csv,
// report.json (schema docs/schemas/locomotion-report.schema.json).
std::map<std::string, std::string> locomotion_files(const LocomotionRun& run,
                                                    const RobotChain& chain,
                                                    const LocomotionSettings& settings,
                                                    const RunDescription& description);

// The report alone (also in locomotion_files).
std::string locomotion_report_json(const LocomotionRun& run, const LocomotionSettings& settings,
                                   const RunDescription& description);

}  // namespace gaittrust::physics
