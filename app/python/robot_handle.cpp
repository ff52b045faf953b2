#include "robot_handle.hpp"

namespace gaittrust::python {

std::shared_ptr<const RobotChain> robot_for(const Gait& gait,
                                            const std::optional<RobotHandle>& robot,
                                            const std::string& function) {
  if (!robot) {
    if (!gait.robot.source.empty()) {
      throw InputError(function, "robot",
                       "expected robot=gaittrust.Robot.from_urdf(...): the gait names the URDF '" +
                           gait.robot.source.urdf + "'");
    }
    return nullptr;
  }
  check_joint_count(gait, *robot->chain, function);
  return robot->chain;
}

}  // namespace gaittrust::python
