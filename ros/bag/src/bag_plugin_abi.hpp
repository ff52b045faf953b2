#pragma once
// The table of entry points the rosbag plug-in (libgaittrust_bag_rosbag.so) hands the CLI. The
// plug-in alone links rosbag_storage and its Boost, so commands that read no bag start without
// them (docs/performance.md, "What a command loads"). Both sides come from one build, so C++
// types cross; errors come back as values, so no exception crosses the dlopen boundary.
#include <gaittrust/bag/bag_reader.hpp>
#include <string>

namespace gaittrust::bag {

struct PluginError {
  enum class Kind { none, input, internal };
  Kind kind = Kind::none;
  std::string source, where, expected;  // InputError's parts; `expected` alone for internal
};

struct PluginTable {
  int abi_version;
  void (*read_trajectory)(const std::string& bag_path, const BagPoseTopic& pose, Trajectory& out,
                          PluginError& error);
  void (*read_phase_log)(const std::string& bag_path, const std::string& topic, PhaseLog& out,
                         PluginError& error);
  void (*read_joint_log)(const std::string& bag_path, const std::string& topic, JointLog& out,
                         PluginError& error);
  void (*read_string)(const std::string& bag_path, const std::string& topic, std::string& out,
                      PluginError& error);
};

// Raised whenever PluginTable or the types it carries change shape.
inline constexpr int kPluginAbiVersion = 3;
inline constexpr const char* kPluginEntryName = "gaittrust_bag_plugin_table";

}  // namespace gaittrust::bag

extern "C" const gaittrust::bag::PluginTable* gaittrust_bag_plugin_table();
