#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/slam/metrics.hpp>
#include <gaittrust/slam/pair_count.hpp>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace gaittrust {

std::vector<std::pair<std::size_t, std::size_t>> associate(const Trajectory& est,
                                                           const Trajectory& gt, double max_dt_s) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  if (!est.stamped && !gt.stamped) {
    for (std::size_t i = 0; i < std::min(est.poses.size(), gt.poses.size()); ++i) {
      pairs.emplace_back(i, i);
    }
    return pairs;
  }
  // Candidates within the window: both trajectories are sorted by time, so a sliding window.
  struct Candidate {
    double dt;
    std::size_t e, g;
  };
  std::vector<Candidate> candidates;
  std::size_t lo = 0;
  for (std::size_t e = 0; e < est.poses.size(); ++e) {
    const double t = est.poses[e].timestamp_s;
    while (lo < gt.poses.size() && gt.poses[lo].timestamp_s <= t - max_dt_s) {
      ++lo;
    }
    for (std::size_t g = lo; g < gt.poses.size() && gt.poses[g].timestamp_s < t + max_dt_s; ++g) {
      const double dt = std::fabs(gt.poses[g].timestamp_s - t);
      if (dt < max_dt_s) {
        candidates.push_back({dt, e, g});
      }
    }
  }
  // Greedy by |dt|; ties by index, so the result does not depend on the sort's stability.
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    return a.dt != b.dt ? a.dt < b.dt : (a.e != b.e ? a.e < b.e : a.g < b.g);
  });
  std::vector<bool> used_e(est.poses.size()), used_g(gt.poses.size());
  for (const auto& c : candidates) {
    if (used_e[c.e] || used_g[c.g]) {
      continue;
    }
    used_e[c.e] = used_g[c.g] = true;
    pairs.emplace_back(c.e, c.g);
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

Similarity umeyama(const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to,
                   bool with_scale) {
  const std::size_t n = from.size();
  if (n < 3 || to.size() != n) {
    throw std::invalid_argument("umeyama needs at least 3 point pairs");
  }
  Eigen::Vector3d mf = Eigen::Vector3d::Zero(), mt = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    mf += from[i];
    mt += to[i];
  }
  mf /= static_cast<double>(n);
  mt /= static_cast<double>(n);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  double var_from = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    cov += (to[i] - mt) * (from[i] - mf).transpose();
    var_from += (from[i] - mf).squaredNorm();
  }
  cov /= static_cast<double>(n);
  var_from /= static_cast<double>(n);
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d s = Eigen::Matrix3d::Identity();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0.0) {
    s(2, 2) = -1.0;
  }
  Similarity out;
  out.rotation = svd.matrixU() * s * svd.matrixV().transpose();
  out.scale = with_scale ? (svd.singularValues().asDiagonal() * s).trace() / var_from : 1.0;
  out.translation = mt - out.scale * out.rotation * mf;
  return out;
}

namespace {

Similarity align(const Trajectory& est, const Trajectory& gt,
                 const std::vector<std::pair<std::size_t, std::size_t>>& pairs,
                 Alignment alignment) {
  if (alignment == Alignment::none) {
    return {};
  }
  std::vector<Eigen::Vector3d> from, to;
  for (const auto& [e, g] : pairs) {
    from.push_back(est.poses[e].position);
    to.push_back(gt.poses[g].position);
  }
  return umeyama(from, to, alignment == Alignment::sim3);
}

double median(std::vector<double> v) {
  if (v.empty()) {
    return 0.0;
  }
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);  // as numpy.median
}

}  // namespace

namespace {

using Pairs = std::vector<std::pair<std::size_t, std::size_t>>;

AteDetail ate_from(const Trajectory& est, const Trajectory& gt, const Pairs& pairs,
                   const Similarity& s) {
  AteDetail out;
  out.error_m.assign(est.poses.size(), std::numeric_limits<double>::quiet_NaN());
  AteResult& r = out.summary;
  r.pairs = pairs.size();
  if (pairs.empty()) {
    return out;
  }
  out.alignment = s;
  r.scale = s.scale;
  std::vector<double> err;
  err.reserve(pairs.size());
  double sum = 0.0, sum2 = 0.0;
  for (const auto& [e, g] : pairs) {
    const double d = (s.apply(est.poses[e].position) - gt.poses[g].position).norm();
    out.error_m[e] = d;
    err.push_back(d);
    sum += d;
    sum2 += d * d;
    r.max_m = std::max(r.max_m, d);
  }
  r.rmse_m = std::sqrt(sum2 / static_cast<double>(err.size()));
  r.mean_m = sum / static_cast<double>(err.size());
  r.median_m = median(err);
  return out;
}

RpeResult rpe_from(const Trajectory& est, const Trajectory& gt, const Pairs& pairs, int delta,
                   const Similarity& s) {
  RpeResult r;
  if (delta < 1 || pairs.size() <= static_cast<std::size_t>(delta)) {
    return r;
  }
  auto aligned = [&](std::size_t e) {
    Eigen::Isometry3d p = est.poses[e].isometry();
    p.translation() = s.apply(p.translation());
    p.linear() = s.rotation * p.linear();
    return p;
  };
  double sum = 0, sum2 = 0, rot2 = 0;
  for (std::size_t i = 0; i + static_cast<std::size_t>(delta) < pairs.size(); ++i) {
    const auto& [e0, g0] = pairs[i];
    const auto& [e1, g1] = pairs[i + static_cast<std::size_t>(delta)];
    const Eigen::Isometry3d dg = gt.poses[g0].isometry().inverse() * gt.poses[g1].isometry();
    const Eigen::Isometry3d dp = aligned(e0).inverse() * aligned(e1);
    const Eigen::Isometry3d err = dg.inverse() * dp;
    const double t = err.translation().norm();
    const double a = Eigen::AngleAxisd(err.linear()).angle() * 180.0 / std::numbers::pi;
    sum += t;
    sum2 += t * t;
    rot2 += a * a;
    r.trans_max_m = std::max(r.trans_max_m, t);
    ++r.pairs;
  }
  const auto n = static_cast<double>(r.pairs);
  r.trans_rmse_m = std::sqrt(sum2 / n);
  r.trans_mean_m = sum / n;
  r.rot_rmse_deg = std::sqrt(rot2 / n);
  return r;
}

}  // namespace

AteDetail ate_detail(const Trajectory& est, const Trajectory& gt, Alignment alignment,
                     double max_dt_s) {
  const auto pairs = associate(est, gt, max_dt_s);
  if (pairs.empty()) {
    return ate_from(est, gt, pairs, {});
  }
  return ate_from(est, gt, pairs, align(est, gt, pairs, alignment));
}

TrajectoryEvaluation evaluate_trajectory(const Trajectory& est, const Trajectory& gt,
                                         Alignment alignment, int delta, double max_dt_s) {
  const auto pairs = associate(est, gt, max_dt_s);
  TrajectoryEvaluation out;
  if (pairs.size() < 3) {
    return out;
  }
  const Similarity s = align(est, gt, pairs, alignment);
  out.ate = ate_from(est, gt, pairs, s);
  out.rpe = rpe_from(est, gt, pairs, delta, s);
  return out;
}

AteResult absolute_trajectory_error(const Trajectory& est, const Trajectory& gt,
                                    Alignment alignment, double max_dt_s) {
  return ate_detail(est, gt, alignment, max_dt_s).summary;
}

RpeResult relative_pose_error(const Trajectory& est, const Trajectory& gt, int delta,
                              Alignment alignment, double max_dt_s) {
  const auto pairs = associate(est, gt, max_dt_s);
  if (delta < 1 || pairs.size() <= static_cast<std::size_t>(delta)) {
    return {};
  }
  return rpe_from(est, gt, pairs, delta, align(est, gt, pairs, alignment));
}

void check_enough_pairs(std::size_t pairs, Alignment alignment, const std::string& source,
                        const std::string& window_name) {
  const std::size_t need = alignment == Alignment::none ? 1 : 3;
  if (pairs < need) {
    throw InputError(source, "",
                     "expected at least " + std::to_string(need) + " associated pose pairs, got " +
                         std::to_string(pairs) + " (check the time stamps and " + window_name +
                         ")");
  }
}

void check_rpe_delta(std::size_t pairs, long long delta, const std::string& delta_name) {
  if (delta < 1 || pairs <= static_cast<std::size_t>(delta)) {
    throw InputError(delta_name, "",
                     "expected fewer than the " + std::to_string(pairs) + " associated pairs");
  }
}

}  // namespace gaittrust
