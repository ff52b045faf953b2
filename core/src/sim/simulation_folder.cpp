#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <gaittrust/error.hpp>
#include <gaittrust/sim/simulation_folder.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <gaittrust/text/output_path.hpp>
#include <string>

namespace gaittrust {

const char* simulation_run_name(SimulationRun run) {
  return run == SimulationRun::unfiltered ? "unfiltered" : "filtered";
}

std::filesystem::path SimulationFolder::trajectory(SimulationRun run) const {
  return dir / (std::string(simulation_run_name(run)) + ".tum");
}

std::filesystem::path SimulationFolder::graph(SimulationRun run) const {
  return dir / (std::string(simulation_run_name(run)) + ".g2o");
}

std::filesystem::path SimulationFolder::map(SimulationRun run) const {
  return dir / (std::string(simulation_run_name(run)) + ".ply");
}

std::filesystem::path SimulationFolder::optimized_trajectory(SimulationRun run) const {
  return dir / (std::string(simulation_run_name(run)) + "_optimized.tum");
}

std::filesystem::path SimulationFolder::optimized_graph(SimulationRun run) const {
  return dir / (std::string(simulation_run_name(run)) + "_optimized.g2o");
}

std::filesystem::path SimulationFolder::optimized_map(SimulationRun run) const {
  return dir / (std::string(simulation_run_name(run)) + "_optimized.ply");
}

namespace fs = std::filesystem;

fs::path check_simulation_output(const fs::path& given) {
  const std::string shown = given.string();
  auto refuse = [&](const std::string& why) -> void {
    throw OutputError("cannot write " + shown + ": " + why);
  };
  std::error_code ec;
  // "sim/" is the folder sim (its parent the current folder), as everywhere an output is named.
  fs::path target = io::normalize_output_path(given.string());
  if (fs::is_symlink(fs::symlink_status(target, ec))) {
    target = fs::weakly_canonical(target, ec);
    if (ec) {
      refuse("cannot follow the link: " + ec.message());
    }
  }
  fs::path parent = target.parent_path();
  if (parent.empty()) {
    parent = ".";
  }
  if (!fs::is_directory(parent, ec)) {
    refuse("its folder " + parent.string() + " does not exist");
  }
  // The staged folder is made beside the target, and the target is swapped out of this folder.
  if (::access(parent.c_str(), W_OK | X_OK) != 0) {
    refuse("its folder " + parent.string() + ": " + std::strerror(errno));
  }
  const fs::file_status st = fs::status(target, ec);
  if (!fs::exists(st)) {
    return target;
  }
  if (!fs::is_directory(st)) {
    refuse("it exists and is not a folder");
  }
  const SimulationFolder existing{target};
  if (fs::is_empty(target, ec)) {
    return target;
  }
  if (!fs::exists(fs::symlink_status(existing.report(), ec))) {
    refuse(
        "it is a folder with files but not a simulation folder (no report.json), and "
        "simulate replaces the whole folder");
  }
  if (!fs::is_regular_file(fs::status(existing.report(), ec))) {
    refuse(existing.report().string() + " is not a file, so this is not a simulation folder");
  }
  return target;
}

SimulationFolderWrite::SimulationFolderWrite(const fs::path& target)
    : target_(check_simulation_output(target)) {
  // A new folder of our own beside the target: mkdir fails on a name that exists.
  for (int n = 0;; ++n) {
    std::string suffix = ".tmp." + std::to_string(::getpid());
    if (n > 0) {
      suffix += '.';
      suffix += std::to_string(n);
    }
    const std::string name = io::temporary_path_beside(target_.string(), suffix);
    live_ = std::make_unique<io::LiveTemporary>(name, io::LiveTemporary::Kind::folder);
    if (::mkdir(name.c_str(), 0777) == 0) {
      staged_.dir = name;
      return;
    }
    live_.reset();  // not ours: a signal must not remove it
    if (errno != EEXIST || n > 1000) {
      throw OutputError("cannot write " + target.string() + ": cannot create " + name + ": " +
                        std::strerror(errno));
    }
  }
}

SimulationFolderWrite::~SimulationFolderWrite() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staged_.dir, ec);
  }
}

void SimulationFolderWrite::commit() {
  std::error_code ec;
  // The new folder keeps the permissions the user gave the old one.
  const fs::file_status old = fs::status(target_, ec);
  if (fs::is_directory(old)) {
    fs::permissions(staged_.dir, old.permissions(), ec);
  }
  io::replace_directory(staged_.dir.string(), target_.string());
  committed_ = true;
  live_.reset();
}

}  // namespace gaittrust
