#pragma once
// Small helpers several test files use, defined once here: the test executables compile in unity
// batches (GAITTRUST_UNITY), where two files' file-local helpers of one name collide.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "scratch_files.hpp"  // test_support::slurp

namespace test_support {

// The repository's tests/data/ folder, with a trailing slash.
inline const std::string kTestData = std::string(GAITTRUST_SOURCE_DIR) + "/tests/data/";

// The shipped gait files (assets/gaits/), with a trailing slash.
inline const std::string kGaitsDir = std::string(GAITTRUST_SOURCE_DIR) + "/assets/gaits/";

inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A path in single quotes, for a shell command line.
inline std::string quoted(const std::filesystem::path& p) {
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "'" + std::string&&.
  std::string q(1, '\'');
  q += p.string();
  q += '\'';
  return q;
}

// An empty folder in the temporary directory, per process: other builds may run the same tests
// at the same time.
inline std::filesystem::path fresh_temp_dir(const char* name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   (std::string(name) + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// The rows of a CSV text (no quoting), each split at its commas.
inline std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream l(line);
    for (std::string cell; std::getline(l, cell, ',');) {
      cells.push_back(cell);
    }
    rows.push_back(cells);
  }
  return rows;
}

}  // namespace test_support
