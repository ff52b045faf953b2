#pragma once
// One error type for every reader and for bad command-line values: it carries the source (a
// file name, "<stdin>" or an option), where in it (a line or a JSON/YAML key path) and what was
// expected, so that every message has the same shape: "SOURCE: WHERE: EXPECTED".
#include <stdexcept>
#include <string>

namespace gaittrust {

class InputError : public std::runtime_error {
 public:
  InputError(std::string source, std::string where, std::string expected);

  const std::string& source() const { return source_; }
  const std::string& where() const { return where_; }
  const std::string& expected() const { return expected_; }

  // The same error attributed to another source (used when a parser ran on text whose file name
  // is known only to the caller).
  InputError with_source(std::string source) const;

 private:
  std::string source_;
  std::string where_;
  std::string expected_;
};

// A file could not be written (directory missing, disk full, permission); the target is untouched.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace gaittrust
