#pragma once
// Files for tests: one scratch folder per test process, fresh sub-folders, whole-file reads.
// Header-only, shared by the unit, GUI and simulation tests.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace test_support {

// <temp>/gaittrust_test_<pid>, created on first use; tests running in parallel do not collide.
inline const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    auto d =
        std::filesystem::temp_directory_path() / ("gaittrust_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

// scratch()/name, emptied: a test that starts from nothing.
inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto d = scratch() / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// The whole file, bytes as they are; "" if it cannot be opened.
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace test_support
