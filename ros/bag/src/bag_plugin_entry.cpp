// The rosbag plug-in's one exported symbol: the readers of bag_reader_rosbag.cpp behind a table,
// with every exception turned into a PluginError (bag_plugin_abi.hpp).
#include <exception>
#include <gaittrust/error.hpp>

#include "bag_plugin_abi.hpp"

namespace gaittrust::bag {
namespace {

template <typename Read>
void guarded(PluginError& error, Read&& read) {
  error = PluginError{};
  try {
    read();
  } catch (const InputError& e) {
    error = {PluginError::Kind::input, e.source(), e.where(), e.expected()};
  } catch (const std::exception& e) {
    error = {PluginError::Kind::internal, "", "", e.what()};
  } catch (...) {
    error = {PluginError::Kind::internal, "", "", "unknown exception in the rosbag plug-in"};
  }
}

void read_trajectory_entry(const std::string& bag_path, const BagPoseTopic& pose, Trajectory& out,
                           PluginError& error) {
  guarded(error, [&] { out = read_bag_trajectory(bag_path, pose); });
}

void read_phase_log_entry(const std::string& bag_path, const std::string& topic, PhaseLog& out,
                          PluginError& error) {
  guarded(error, [&] { out = read_bag_phase_log(bag_path, topic); });
}

void read_joint_log_entry(const std::string& bag_path, const std::string& topic, JointLog& out,
                          PluginError& error) {
  guarded(error, [&] { out = read_bag_joint_log(bag_path, topic); });
}

void read_string_entry(const std::string& bag_path, const std::string& topic, std::string& out,
                       PluginError& error) {
  guarded(error, [&] { out = read_bag_string(bag_path, topic); });
}

constexpr PluginTable kTable{kPluginAbiVersion, &read_trajectory_entry, &read_phase_log_entry,
                             &read_joint_log_entry, &read_string_entry};

}  // namespace
}  // namespace gaittrust::bag

extern "C" __attribute__((visibility("default"))) const gaittrust::bag::PluginTable*
gaittrust_bag_plugin_table() {
  return &gaittrust::bag::kTable;
}
