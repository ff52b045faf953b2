#pragma once
// The rosbag options of replay, ate and rpe (docs/ros.md): `--bag F --pose-topic T
// [--frames PARENT CHILD]` for the trajectory (the estimate), `--phase-topic T` (replay) and
// `--groundtruth-topic T [--groundtruth-frames PARENT CHILD]` (ate, rpe); F a ROS 1 bag or an MCAP
// file (told apart by content). The readers are in the gaittrust_bag library, which says "built
// without rosbag support" when it was (MCAP is read without it).
#include <CLI/CLI.hpp>
#include <gaittrust/slam/phase_log.hpp>
#include <gaittrust/slam/trajectory.hpp>
#include <string>
#include <utility>
#include <vector>

namespace gaittrust::cli {

struct BagOptions {
  std::string bag, pose_topic, phase_topic, groundtruth_topic;
  std::vector<std::string> frames, groundtruth_frames;
  bool given() const { return !bag.empty(); }
};

// --bag, --pose-topic, --frames; with_phase adds --phase-topic, with_groundtruth the ground
// truth's topic and frames.
void add_bag_options(CLI::App* cmd, BagOptions& o, bool with_phase, bool with_groundtruth);

// The trajectory on --pose-topic (InputError without --bag or --pose-topic).
Trajectory load_bag_trajectory(const BagOptions& o);
PhaseLog load_bag_phase_log(const BagOptions& o);

// ate, rpe, before their other checks: without --bag, --estimate and --groundtruth are required
// (with it, load_estimate_and_groundtruth checks the sides).
void require_estimate_and_groundtruth(const BagOptions& o, const std::string& estimate,
                                      const std::string& groundtruth);

// ate, rpe: the estimate from --estimate or the bag's --pose-topic, the ground truth from
// --groundtruth or the bag's --groundtruth-topic (exactly one of each); warnings on stderr.
std::pair<Trajectory, Trajectory> load_estimate_and_groundtruth(const BagOptions& o,
                                                                const std::string& estimate,
                                                                const std::string& groundtruth);

}  // namespace gaittrust::cli
