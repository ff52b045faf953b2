#pragma once
// optimize's CSV files (pareto.csv, all.csv) as rows of cells, for the tests that read them: a
// line ending in ',' has an empty last cell (an empty timing_file).
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "../support/scratch_files.hpp"

namespace test_support {

using CsvRows = std::vector<std::vector<std::string>>;

inline CsvRows read_optimize_csv(const std::filesystem::path& p) {
  CsvRows rows;
  std::istringstream in(slurp(p));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream l(line);
    for (std::string cell; std::getline(l, cell, ',');) {
      cells.push_back(cell);
    }
    if (!line.empty() && line.back() == ',') {
      cells.emplace_back();
    }
    rows.push_back(cells);
  }
  return rows;
}

}  // namespace test_support
