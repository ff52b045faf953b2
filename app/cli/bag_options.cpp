#include "cli/bag_options.hpp"

#include <cstdio>
#include <gaittrust/bag/bag_reader.hpp>
#include <gaittrust/error.hpp>
#include <gaittrust/io/trajectory_file.hpp>

#include "cli/common.hpp"

namespace gaittrust::cli {

namespace {

Trajectory read_topic(const BagOptions& o, const std::string& option, const std::string& topic,
                      const std::vector<std::string>& frames) {
  if (!o.given()) {
    throw InputError(option, "", "expected --bag F with " + option);
  }
  bag::BagPoseTopic q;
  q.topic = topic;
  if (frames.size() == 2) {
    q.parent_frame = frames[0];
    q.child_frame = frames[1];
  }
  Trajectory t = bag::read_bag_trajectory(o.bag, q);
  for (const auto& w : t.warnings) {
    std::fprintf(stderr, "gaittrust: warning: %s\n", w.c_str());
  }
  return t;
}

Trajectory read_file(const std::string& path) {
  Trajectory t = io::read_trajectory_file(path);
  for (const auto& w : t.warnings) {
    std::fprintf(stderr, "gaittrust: warning: %s\n", w.c_str());
  }
  if (!t.stamped) {
    throw InputError(path, "",
                     "expected time stamps (TUM) to associate with the bag's poses, got KITTI");
  }
  return t;
}

}  // namespace

void add_bag_options(CLI::App* cmd, BagOptions& o, bool with_phase, bool with_groundtruth) {
  auto* bag = cmd->add_option("--bag", o.bag,
                              "ROS 1 bag or MCAP file (ROS 2 bag) to read the trajectory from");
  cmd->add_option("--pose-topic", o.pose_topic,
                  "Bag topic of the poses: PoseStamped, PoseWithCovarianceStamped, Odometry or "
                  "tf (with --frames)")
      ->needs(bag);
  cmd->add_option("--frames", o.frames, "With a tf topic: the PARENT and CHILD frames")
      ->expected(2)
      ->needs(bag);
  if (with_phase) {
    cmd->add_option("--phase-topic", o.phase_topic,
                    "Bag topic of the phase: std_msgs/Float64 (at its receive time) or stamped")
        ->needs(bag);
  }
  if (with_groundtruth) {
    cmd->add_option("--groundtruth-topic", o.groundtruth_topic,
                    "Bag topic of the ground truth (types as --pose-topic)")
        ->needs(bag);
    cmd->add_option("--groundtruth-frames", o.groundtruth_frames,
                    "With a tf ground-truth topic: the PARENT and CHILD frames")
        ->expected(2)
        ->needs(bag);
  }
}

Trajectory load_bag_trajectory(const BagOptions& o) {
  if (o.pose_topic.empty()) {
    throw InputError("--bag", "", "expected --pose-topic T with --bag");
  }
  return read_topic(o, "--pose-topic", o.pose_topic, o.frames);
}

PhaseLog load_bag_phase_log(const BagOptions& o) {
  return bag::read_bag_phase_log(o.bag, o.phase_topic);
}

void require_estimate_and_groundtruth(const BagOptions& o, const std::string& estimate,
                                      const std::string& groundtruth) {
  if (!o.given()) {
    require_option("--estimate", estimate);
    require_option("--groundtruth", groundtruth);
  }
}

std::pair<Trajectory, Trajectory> load_estimate_and_groundtruth(const BagOptions& o,
                                                                const std::string& estimate,
                                                                const std::string& groundtruth) {
  if (!o.given()) {
    if (estimate.empty() || groundtruth.empty()) {
      throw InputError(estimate.empty() ? "--estimate" : "--groundtruth", "",
                       "expected a file (or --bag F --pose-topic T [--groundtruth-topic T])");
    }
    return load_trajectory_pair(estimate, groundtruth);
  }
  if (estimate.empty() == o.pose_topic.empty()) {
    throw InputError("--estimate", "", "expected either --estimate F or --bag's --pose-topic T");
  }
  if (groundtruth.empty() == o.groundtruth_topic.empty()) {
    throw InputError("--groundtruth", "",
                     "expected either --groundtruth F or --bag's --groundtruth-topic T");
  }
  if (!estimate.empty() && !groundtruth.empty()) {
    throw InputError("--bag", "", "expected --pose-topic T or --groundtruth-topic T with --bag");
  }
  // A file on one side is read with the file's rules, and must carry time stamps.
  Trajectory est = estimate.empty() ? load_bag_trajectory(o) : read_file(estimate);
  Trajectory gt = groundtruth.empty() ? read_topic(o, "--groundtruth-topic", o.groundtruth_topic,
                                                   o.groundtruth_frames)
                                      : read_file(groundtruth);
  return {std::move(est), std::move(gt)};
}

}  // namespace gaittrust::cli
