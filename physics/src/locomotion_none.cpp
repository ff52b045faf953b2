// A build without MuJoCo (GAITTRUST_BUILD_PHYSICS off, or libmujoco-dev not found): the command
// line's `locomote` says so instead of simulating.
#include <gaittrust/error.hpp>
#include <gaittrust/physics/locomotion.hpp>

namespace gaittrust::physics {

std::string mujoco_version() {
  return "none";
}

LocomotionRun run_locomotion(const RobotChain&, const JointDrive&, const LocomotionSettings&,
                             const Eigen::Matrix3d&, const std::atomic<bool>*) {
  throw InputError("locomote", "",
                   "expected a gaittrust built with physics; this one was built without MuJoCo "
                   "(GAITTRUST_BUILD_PHYSICS, libmujoco-dev)");
}

}  // namespace gaittrust::physics
