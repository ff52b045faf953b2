// The bag readers of the CLI: the rosbag plug-in is loaded on the first bag read, so every other
// command starts without ROS and Boost (bag_plugin_abi.hpp). It is looked for beside the program
// as installed (BINDIR/../LIBDIR/gaittrust), then where this build put it;
// GAITTRUST_BAG_PLUGIN names another file.
#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <gaittrust/bag/bag_reader.hpp>
#include <gaittrust/error.hpp>
#include <gaittrust/io/mcap_file.hpp>
#include <gaittrust/io/mcap_topics.hpp>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "bag_plugin_abi.hpp"

namespace gaittrust::bag {
namespace {

std::string program_folder() {
  std::string buf(4096, '\0');
  const ssize_t n = ::readlink("/proc/self/exe", buf.data(), buf.size() - 1);
  if (n <= 0) {
    return {};
  }
  buf.resize(static_cast<std::size_t>(n));
  const auto slash = buf.rfind('/');
  return slash == std::string::npos ? std::string{} : buf.substr(0, slash);
}

std::vector<std::string> plugin_candidates() {
  if (const char* env = std::getenv("GAITTRUST_BAG_PLUGIN"); env != nullptr && *env != '\0') {
    return {env};
  }
  std::vector<std::string> paths;
  if (const std::string dir = program_folder(); !dir.empty()) {
    // Lexically normal, so messages (and the loader's record) name PREFIX/lib/..., not bin/../lib.
    paths.push_back((std::filesystem::path(dir) / GAITTRUST_BAG_PLUGIN_FROM_BINDIR)
                        .lexically_normal()
                        .string());
  }
  paths.emplace_back(GAITTRUST_BAG_PLUGIN_BUILD_PATH);
  return paths;
}

struct Loaded {
  const PluginTable* table = nullptr;
  std::string failure;  // why no plug-in loaded, for the error message
};

Loaded load_plugin() {
  Loaded result;
  for (const auto& path : plugin_candidates()) {
    if (::access(path.c_str(), R_OK) != 0) {
      result.failure += (result.failure.empty() ? "" : "; ") + path + ": not found";
      continue;
    }
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* why = ::dlerror();
      result.failure += (result.failure.empty() ? "" : "; ") + std::string(why ? why : path);
      continue;
    }
    using Entry = const PluginTable* (*)();
    auto entry = reinterpret_cast<Entry>(::dlsym(handle, kPluginEntryName));
    const PluginTable* table = entry != nullptr ? entry() : nullptr;
    if (table == nullptr || table->abi_version != kPluginAbiVersion) {
      result.failure += (result.failure.empty() ? "" : "; ") + path +
                        ": not a rosbag plug-in of this gaittrust build";
      ::dlclose(handle);
      continue;
    }
    result.table = table;  // stays loaded until the program ends
    return result;
  }
  return result;
}

const PluginTable& plugin(const std::string& bag_path) {
  static std::once_flag once;
  static Loaded loaded;
  std::call_once(once, [] { loaded = load_plugin(); });
  if (loaded.table == nullptr) {
    throw InputError(bag_path, "",
                     "expected gaittrust's rosbag plug-in to load (" + loaded.failure +
                         "); reinstall gaittrust or set GAITTRUST_BAG_PLUGIN");
  }
  return *loaded.table;
}

void rethrow(const PluginError& e) {
  if (e.kind == PluginError::Kind::input) {
    throw InputError(e.source, e.where, e.expected);
  }
  if (e.kind == PluginError::Kind::internal) {
    throw std::runtime_error(e.expected);
  }
}

}  // namespace

bool rosbag_support() {
  return true;
}

Trajectory read_bag_trajectory(const std::string& given_path, const BagPoseTopic& pose) {
  const std::string bag_path = io::mcap_file_of_folder(given_path);
  if (io::is_mcap_file(bag_path)) {
    return io::read_mcap_trajectory(bag_path, pose.topic, pose.parent_frame, pose.child_frame);
  }
  Trajectory out;
  PluginError error;
  plugin(bag_path).read_trajectory(bag_path, pose, out, error);
  rethrow(error);
  return out;
}

PhaseLog read_bag_phase_log(const std::string& given_path, const std::string& topic) {
  const std::string bag_path = io::mcap_file_of_folder(given_path);
  if (io::is_mcap_file(bag_path)) {
    return io::read_mcap_phase_log(bag_path, topic);
  }
  PhaseLog out;
  PluginError error;
  plugin(bag_path).read_phase_log(bag_path, topic, out, error);
  rethrow(error);
  return out;
}

JointLog read_bag_joint_log(const std::string& given_path, const std::string& topic) {
  const std::string bag_path = io::mcap_file_of_folder(given_path);
  if (io::is_mcap_file(bag_path)) {
    return io::read_mcap_joint_log(bag_path, topic);
  }
  JointLog out;
  PluginError error;
  plugin(bag_path).read_joint_log(bag_path, topic, out, error);
  rethrow(error);
  return out;
}

std::string read_bag_string(const std::string& given_path, const std::string& topic) {
  const std::string bag_path = io::mcap_file_of_folder(given_path);
  if (io::is_mcap_file(bag_path)) {
    return io::read_mcap_string(bag_path, topic);
  }
  std::string out;
  PluginError error;
  plugin(bag_path).read_string(bag_path, topic, out, error);
  rethrow(error);
  return out;
}

}  // namespace gaittrust::bag
