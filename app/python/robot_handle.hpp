#pragma once
// The Python module's Robot: a shared RobotChain (robot_bindings.cpp), and the robot a curve or a
// trust table is computed on.
#include <gaittrust/error.hpp>
#include <gaittrust/model/gait.hpp>
#include <gaittrust/model/robot_chain.hpp>
#include <gaittrust/model/robot_source.hpp>
#include <memory>
#include <optional>
#include <string>

namespace gaittrust::python {

struct RobotHandle {
  std::shared_ptr<const RobotChain> chain;
  // What it was read from, so a Robot pickles (to Dask workers) without its file.
  std::string urdf_xml, source;
  RobotSource choice;
};

// The chain for `robot` (null: the built-in chain); InputError naming `function` when the joint
// counts differ, or when no robot is given for a gait that names a URDF.
std::shared_ptr<const RobotChain> robot_for(const Gait& gait,
                                            const std::optional<RobotHandle>& robot,
                                            const std::string& function);

}  // namespace gaittrust::python
