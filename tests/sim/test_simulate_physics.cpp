// `simulate --motion physics` as a user runs it (issue 23 section 5): the camera rides the head of
// the MuJoCo run `locomote` makes with the same flags, bumps lift it, and what physics cannot mean
// together with the pseudo motion model's options is exit 2 before any work.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <gaittrust/io/phase_log_file.hpp>
#include <gaittrust/io/simulation_report_file.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "../support/help_options.hpp"
#include "../support/run_program.hpp"

namespace fs = std::filesystem;
using gaittrust::StampedPose;
using gaittrust::Trajectory;

namespace {

using test_support::scratch;

// A short run: 10 fps (every frame on locomote's 100 Hz rows), 320x240, no blur.
const std::string kShort = " --fps 10 --size 320x240 --subframes 1";

std::string physics_run(const std::string& flags, const std::string& name) {
  const fs::path out = scratch() / name;
  const auto r =
      test_support::run("simulate --preset slither --threshold-deg 10 --motion physics " + flags +
                        kShort + " --out '" + out.string() + "'");
  EXPECT_EQ(r.code, 0) << r.err;
  return out.string();
}

// The pose of `t` in `tr` (its stamp within 1e-9 s), or null.
const StampedPose* pose_at_stamp(const Trajectory& tr, double t) {
  const auto it = std::find_if(tr.poses.begin(), tr.poses.end(), [&](const StampedPose& p) {
    return std::abs(p.timestamp_s - t) < 1e-9;
  });
  return it == tr.poses.end() ? nullptr : &*it;
}

// Range of the camera's height over the frames from `from_s` on.
double height_range_m(const Trajectory& tr, double from_s) {
  double lo = 1e9, hi = -1e9;
  for (const StampedPose& p : tr.poses) {
    if (p.timestamp_s >= from_s) {
      lo = std::min(lo, p.position.z());
      hi = std::max(hi, p.position.z());
    }
  }
  return hi - lo;
}

}  // namespace

#if GAITTRUST_HAS_PHYSICS

TEST(SimulatePhysics, TheGroundTruthIsLocomotesHeadPathForTheSameFlagsAndSeed) {
  const std::string flags =
      "--cycles-per-s 0.5 --ground bumps:0.02 --friction 0.6 --servo-kp 15 --seed 4";
  const std::string sim = physics_run(flags + " --duration 2", "phys_same");
  const fs::path loco = scratch() / "loco_same";
  const auto r = test_support::run("locomote --preset slither " + flags +
                                   " --duration 2.1 --out '" + loco.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const Trajectory gt = gaittrust::io::read_trajectory_file(sim + "/groundtruth.tum");
  const Trajectory head = gaittrust::io::read_trajectory_file((loco / "head.tum").string());
  ASSERT_EQ(gt.poses.size(), 20u);
  double moved = 0.0;
  for (const StampedPose& p : gt.poses) {
    const StampedPose* q = pose_at_stamp(head, p.timestamp_s);
    ASSERT_NE(q, nullptr) << p.timestamp_s;
    EXPECT_LT((p.position - q->position).norm(), 1e-9) << p.timestamp_s;
    EXPECT_LT(p.orientation.angularDistance(q->orientation), 1e-9) << p.timestamp_s;
    moved = std::max(moved, (p.position - gt.poses.front().position).norm());
  }
  EXPECT_GT(moved, 0.02);  // the head did move: the check compares paths, not two rests
  // The chassis written beside it is locomote's too, at locomote's times.
  const Trajectory chassis = gaittrust::io::read_trajectory_file(sim + "/chassis.tum");
  const Trajectory loco_chassis =
      gaittrust::io::read_trajectory_file((loco / "chassis.tum").string());
  int matched = 0;
  for (const StampedPose& p : loco_chassis.poses) {
    if (const StampedPose* q = pose_at_stamp(chassis, p.timestamp_s)) {
      EXPECT_LT((p.position - q->position).norm(), 1e-9) << p.timestamp_s;
      ++matched;
    }
  }
  EXPECT_GE(matched, 200);
  const auto report = gaittrust::io::read_simulation_report(sim + "/report.json");
  EXPECT_EQ(report.motion, gaittrust::MotionKind::physics);
  const auto locomotion = nlohmann::json::parse(test_support::slurp(sim + "/locomotion.json"));
  EXPECT_EQ(locomotion["settings"]["ground"], "bumps:0.02");
}

TEST(SimulatePhysics, BumpsMoveTheHeadUpAndDown) {
  const std::string flags = "--cycles-per-s 0.25 --duration 4 --seed 1";
  const Trajectory plane =
      gaittrust::io::read_trajectory_file(physics_run(flags, "phys_plane") + "/groundtruth.tum");
  const Trajectory bumps = gaittrust::io::read_trajectory_file(
      physics_run(flags + " --ground bumps:0.03", "phys_bumps") + "/groundtruth.tum");
  // After the first second (the body settling from rest): slither on a plane keeps the head
  // within 2 cm of height, over 3 cm bumps it rides them.
  const double flat = height_range_m(plane, 1.0), rough = height_range_m(bumps, 1.0);
  EXPECT_LT(flat, 0.025);
  EXPECT_GT(rough, flat + 0.01) << "plane " << flat << " m, bumps " << rough << " m";
}

#endif

TEST(SimulatePhysics, OptionsThatDoNotGoTogetherAreExitTwoBeforeAnyWork) {
  const fs::path out = scratch() / "phys_bad";
  const std::string base = "simulate --preset slither --threshold-deg 10 ";
  const std::string tail = " --duration 1 --out '" + out.string() + "'";
  struct Case {
    std::string flags, names;
  };
  const Case cases[] = {
    {"--motion physics --speed-m-s 0.1", "--speed-m-s"},
    {"--motion physics --dwell 2", "--dwell"},
    {"--motion physics --direction forward", "--direction"},
    {"--motion physics --stride-m 0.1", "--stride-m"},
    {"--ground bumps:0.02", "--motion physics"},
    {"--motion stride --friction 0.3", "--motion physics"},
#if GAITTRUST_HAS_PHYSICS
    {"--motion physics --ground bumps:5", "--ground"},
    {"--motion physics --inertia solid", "--inertia"},
    {"--motion physics --dt 0", "--dt"},
#else
    {"--motion physics", "built without MuJoCo"},
#endif
    {"--motion teleport", "--motion"},
  };
  for (const Case& c : cases) {
    const auto r = test_support::run(base + c.flags + tail);
    EXPECT_EQ(r.code, 2) << c.flags << ": " << r.err;
    EXPECT_NE(r.err.find(c.names), std::string::npos) << c.flags << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.flags;
  }
}

// Every option of `simulate --help`, the physical ones included, is in docs/cli.md's simulate
// section.
TEST(SimulatePhysics, EveryOptionOfSimulateIsDocumented) {
  const auto help = test_support::run("simulate --help");
  ASSERT_EQ(help.code, 0) << help.err;
  const std::string section =
      test_support::cli_doc_section(GAITTRUST_SOURCE_DIR, "## `gaittrust simulate`");
  ASSERT_FALSE(section.empty());
  const std::vector<std::string> options = test_support::help_options(help.out);
  for (const std::string& option : options) {
    EXPECT_NE(section.find(option), std::string::npos) << option;
  }
  EXPECT_GT(options.size(), 30u);
}
