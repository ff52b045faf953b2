#pragma once
// Runs a program as a user would, through the shell, and captures its exit code and output.
#include <sys/wait.h>

#include <atomic>
#include <cstdlib>
#include <string>

#include "scratch_files.hpp"

namespace test_support {

struct RunResult {
  int code = -1;  // the exit status; -1 if the program did not exit normally
  std::string out, err;
};

// `program args` with stdin from /dev/null; `args` is shell text (quote paths yourself).
inline RunResult run_program(const std::string& program, const std::string& args) {
  static std::atomic<unsigned> count{0};
  const std::string tag = std::to_string(count.fetch_add(1));
  const auto out = scratch() / ("stdout." + tag), err = scratch() / ("stderr." + tag);
  const std::string cmd =
      "'" + program + "' " + args + " >'" + out.string() + "' 2>'" + err.string() + "' </dev/null";
  const int status = std::system(cmd.c_str());
  RunResult r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

#ifdef GAITTRUST_CLI
// The `gaittrust` program under test.
inline RunResult run(const std::string& args) {
  return run_program(GAITTRUST_CLI, args);
}
#endif

}  // namespace test_support
