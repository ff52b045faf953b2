#pragma once
// RGB-D visual odometry, frame to keyframe, in the manner of RGBDSLAM's front end: ORB features,
// descriptor matching with a ratio test, RANSAC on 3D-2D correspondences (the keyframe's features
// lifted by its depth, the current frame's pixels), and acceptance rules: enough features, enough
// matches, enough inliers, a plausible motion. A rejected frame is a tracking failure and adds
// nothing. Like RGBDSLAM's back end, each tracked frame is also matched against earlier
// keyframes, the few most recent and a few drawn at random (seeded) from the whole past; every
// match that passes the same rules is a further edge of the pose graph (loop closures when the
// camera sees a place again). OpenCV stays inside the implementation (library gaittrust_vision).
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace gaittrust::vision {

struct PinholeCamera {
  int width = 640, height = 480;
  double fx = 0, fy = 0, cx = 0, cy = 0;
};

struct VoParams {
  int max_features = 1000;
  int min_features = 60;   // fewer: the frame cannot be matched robustly
  int min_inliers = 25;    // RGBDSLAM's "hit threshold" in spirit
  double ratio = 0.8;      // Lowe's ratio test
  double ransac_px = 3.0;  // reprojection error of an inlier
  int ransac_iterations = 300;
  double max_step_m = 0.5;             // larger jumps from the keyframe are rejected as implausible
  double keyframe_step_m = 0.15;       // a new keyframe after this much translation,
  double keyframe_turn_deg = 12.0;     // or this much rotation,
  double keyframe_inlier_share = 0.4;  // or when inliers fall below this share of the keyframe's
  double min_depth_m = 0.4, max_depth_m = 4.0;
  // The noise the edges' information assumes: keypoints to within pixel_sigma_px, depth to
  // within depth_sigma_m + depth_sigma_quad_m (z - 0.4 m)^2 / m^2 (the simulated Kinect's).
  double pixel_sigma_px = 1.0;
  double depth_sigma_m = 0.0012, depth_sigma_quad_m = 0.0019;
  // Further matches of each tracked frame, besides the odometry's keyframe: the keyframes made
  // just before it, and keyframes drawn without replacement from all older ones.
  int recent_keyframes = 3;
  int sampled_keyframes = 3;
  unsigned sample_seed = 1;       // the draws repeat with the seed
  double max_match_step_m = 2.0;  // the plausibility rule for them (they may be far back in time)
};

// A match of the current frame against a keyframe that passed the rules.
struct KeyframeMatch {
  long long keyframe_id = -1;
  bool sampled = false;  // drawn from the whole past (else one of the recent keyframes)
  int matches = 0, inliers = 0;
  Eigen::Isometry3d keyframe_from_camera = Eigen::Isometry3d::Identity();
  // Over g2o's error of keyframe_from_camera (first-order PnP covariance, inverted).
  Eigen::Matrix<double, 6, 6> information = Eigen::Matrix<double, 6, 6>::Zero();
};

struct VoResult {
  bool tracked = false;
  std::string failure;  // why not, when not tracked
  int features = 0, matches = 0, inliers = 0;
  long long keyframe_id = -1;                                              // the frame matched to
  Eigen::Isometry3d keyframe_from_camera = Eigen::Isometry3d::Identity();  // the measured edge
  Eigen::Matrix<double, 6, 6> information = Eigen::Matrix<double, 6, 6>::Zero();  // and its
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();
  bool became_keyframe = false;
  // With tracked: the further matches that passed (in candidate order), of `candidates` tried.
  std::vector<KeyframeMatch> further_matches;
  int candidates = 0;
};

class VisualOdometry {
 public:
  VisualOdometry(const PinholeCamera& camera, const VoParams& params = {});
  ~VisualOdometry();
  VisualOdometry(const VisualOdometry&) = delete;
  VisualOdometry& operator=(const VisualOdometry&) = delete;

  // gray: width x height 8-bit, depth_m: metres (0 = none), both row-major, top row first. The
  // first frame that can be tracked is placed at `initial_world_from_camera`.
  VoResult process(long long frame_id, const unsigned char* gray, const float* depth_m,
                   const Eigen::Isometry3d& initial_world_from_camera);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gaittrust::vision
