#pragma once
// A command's `--help` against its docs/cli.md section: the options the help lists (lines that
// begin with `--`, `--help` left out) and the section's text, so a test can ask that every option
// is documented.
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "scratch_files.hpp"

namespace test_support {

inline std::vector<std::string> help_options(const std::string& help) {
  std::vector<std::string> options;
  std::istringstream lines(help);
  for (std::string line; std::getline(lines, line);) {
    const auto dash = line.find("--");
    if (dash == std::string::npos || line.find_first_not_of(' ') != dash) {
      continue;
    }
    const std::string option = line.substr(dash, line.find_first_of(" ,=", dash) - dash);
    if (option != "--help") {
      options.push_back(option);
    }
  }
  return options;
}

// From the heading that starts with `heading` to the next `## ` heading; empty if none.
inline std::string cli_doc_section(const std::filesystem::path& source_dir,
                                   const std::string& heading) {
  const std::string doc = slurp(source_dir / "docs" / "cli.md");
  const auto at = doc.find(heading);
  return at == std::string::npos ? "" : doc.substr(at, doc.find("\n## ", at + 1) - at);
}

}  // namespace test_support
