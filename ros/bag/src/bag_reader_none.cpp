// The bag readers of a build without rosbag_storage: the options exist, their use says why not.
#include <gaittrust/bag/bag_reader.hpp>
#include <gaittrust/error.hpp>

namespace gaittrust::bag {

namespace {

[[noreturn]] void unsupported(const std::string& bag_path) {
  throw InputError(bag_path, "",
                   "gaittrust was built without rosbag support: expected a build configured "
                   "with librosbag-storage-dev installed and GAITTRUST_BUILD_ROS=ON");
}

}  // namespace

bool rosbag_support() {
  return false;
}

Trajectory read_bag_trajectory(const std::string& bag_path, const BagPoseTopic&) {
  unsupported(bag_path);
}

PhaseLog read_bag_phase_log(const std::string& bag_path, const std::string&) {
  unsupported(bag_path);
}

JointLog read_bag_joint_log(const std::string& bag_path, const std::string&) {
  unsupported(bag_path);
}

}  // namespace gaittrust::bag
