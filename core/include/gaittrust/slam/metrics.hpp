#pragma once
// Trajectory metrics as the TUM benchmark and evo compute them: association by time stamps,
// Umeyama alignment in SE(3) or Sim(3), absolute trajectory error and relative pose error.
#include <gaittrust/slam/trajectory.hpp>
#include <optional>
#include <utility>
#include <vector>

namespace gaittrust {

// The TUM rule: every (estimate, ground truth) pair with |dt| < max_dt is a candidate; candidates
// are taken greedily by increasing |dt|, each stamp at most once; the pairs are ordered by time.
// Two KITTI trajectories are associated by index. Returns (estimate index, ground-truth index).
std::vector<std::pair<std::size_t, std::size_t>> associate(const Trajectory& estimate,
                                                           const Trajectory& groundtruth,
                                                           double max_dt_s = 0.02);

enum class Alignment { none, se3, sim3 };

struct Similarity {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  double scale = 1.0;
  Eigen::Vector3d apply(const Eigen::Vector3d& p) const {
    return scale * (rotation * p) + translation;
  }
};

// Umeyama (1991): the similarity (or rigid motion, without scale) taking `from` onto `to`
// in the least-squares sense. Needs at least 3 points (throws std::invalid_argument).
Similarity umeyama(const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to,
                   bool with_scale);

struct AteResult {
  std::size_t pairs = 0;
  double rmse_m = 0, mean_m = 0, median_m = 0, max_m = 0, scale = 1;
};

struct RpeResult {
  std::size_t pairs = 0;
  double trans_rmse_m = 0, trans_mean_m = 0, trans_max_m = 0, rot_rmse_deg = 0;
};

AteResult absolute_trajectory_error(const Trajectory& estimate, const Trajectory& groundtruth,
                                    Alignment alignment, double max_dt_s = 0.02);
// The ATE with what it is made of: the alignment found and each estimate pose's error (NaN for a
// pose without a ground-truth partner). Fewer than 3 pairs with an alignment: invalid_argument.
struct AteDetail {
  AteResult summary;
  Similarity alignment;
  std::vector<double> error_m;  // one per estimate pose
};
AteDetail ate_detail(const Trajectory& estimate, const Trajectory& groundtruth, Alignment alignment,
                     double max_dt_s = 0.02);

// The ATE (with its detail) and the RPE over `delta` frames from one association and one
// alignment: what a review of one trajectory needs, at the cost of one. No ATE (nullopt) with
// fewer than 3 pairs; the RPE has 0 pairs when there are not more than `delta`.
struct TrajectoryEvaluation {
  std::optional<AteDetail> ate;
  RpeResult rpe;
};
TrajectoryEvaluation evaluate_trajectory(const Trajectory& estimate, const Trajectory& groundtruth,
                                         Alignment alignment, int delta, double max_dt_s = 0.02);

// Over associated pairs `delta` apart: the error of (G_i^-1 G_{i+K})^-1 (P_i^-1 P_{i+K}), with
// the estimate aligned as for the ATE.
RpeResult relative_pose_error(const Trajectory& estimate, const Trajectory& groundtruth, int delta,
                              Alignment alignment, double max_dt_s = 0.02);

}  // namespace gaittrust
