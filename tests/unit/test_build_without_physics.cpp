// A gaittrust built without MuJoCo (GAITTRUST_BUILD_PHYSICS off or libmujoco-dev missing; CI's
// ASan build is one): the physics commands say so, exit 2, and write nothing. In a build with
// physics these skip: tests/physics runs the real commands.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../support/run_program.hpp"
#include "../support/shared_helpers.hpp"

namespace {

namespace fs = std::filesystem;

void expect_refused_without_physics(const std::string& args, const fs::path& out) {
  const test_support::RunResult r = test_support::run(args);
  EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
  // locomote: "... built without MuJoCo ..."; optimize: "... needs the physics library (MuJoCo),
  // and this build has none ...".
  EXPECT_NE(r.err.find("MuJoCo"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
  EXPECT_FALSE(fs::exists(out)) << out;
}

TEST(WithoutPhysics, LocomoteSaysTheBuildHasNoPhysicsAndWritesNothing) {
  if (GAITTRUST_HAVE_PHYSICS) {
    GTEST_SKIP() << "this build has physics (tests/physics runs locomote)";
  }
  const fs::path out = test_support::scratch() / "no_physics_locomote";
  fs::remove_all(out);
  expect_refused_without_physics(
      "locomote --preset sidewind --cycles 1 --out " + test_support::quoted(out.string()), out);
}

TEST(WithoutPhysics, OptimizeWithAPhysicsObjectiveSaysSoBeforeItSearches) {
  if (GAITTRUST_HAVE_PHYSICS) {
    GTEST_SKIP() << "this build has physics (tests/optimize runs the physics objectives)";
  }
  const fs::path out = test_support::scratch() / "no_physics_optimize";
  fs::remove_all(out);
  expect_refused_without_physics(
      "optimize --preset slither --vary lateral.amplitude_rad=0.4:0.8 --objectives speed "
      "--threshold-deg 15 --population 8 --generations 1 --out " +
          test_support::quoted(out.string()),
      out);
}

}  // namespace
