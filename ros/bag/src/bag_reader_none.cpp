// The bag readers of a build without rosbag_storage: the options exist, their use says why not.
#include <gaittrust/bag/bag_reader.hpp>
#include <gaittrust/error.hpp>
#include <gaittrust/io/mcap_file.hpp>
#include <gaittrust/io/mcap_topics.hpp>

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

Trajectory read_bag_trajectory(const std::string& given_path, const BagPoseTopic& pose) {
  const std::string bag_path = io::mcap_file_of_folder(given_path);
  if (io::is_mcap_file(bag_path)) {
    return io::read_mcap_trajectory(bag_path, pose.topic, pose.parent_frame, pose.child_frame);
  }
  unsupported(bag_path);
}

PhaseLog read_bag_phase_log(const std::string& given_path, const std::string& topic) {
  const std::string bag_path = io::mcap_file_of_folder(given_path);
  if (io::is_mcap_file(bag_path)) {
    return io::read_mcap_phase_log(bag_path, topic);
  }
  unsupported(bag_path);
}

JointLog read_bag_joint_log(const std::string& given_path, const std::string& topic) {
  const std::string bag_path = io::mcap_file_of_folder(given_path);
  if (io::is_mcap_file(bag_path)) {
    return io::read_mcap_joint_log(bag_path, topic);
  }
  unsupported(bag_path);
}

std::string read_bag_string(const std::string& given_path, const std::string& topic) {
  const std::string bag_path = io::mcap_file_of_folder(given_path);
  if (io::is_mcap_file(bag_path)) {
    return io::read_mcap_string(bag_path, topic);
  }
  unsupported(bag_path);
}

}  // namespace gaittrust::bag
