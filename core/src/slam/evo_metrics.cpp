#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/slam/evo_metrics.hpp>
#include <gaittrust/text/python_float.hpp>
#include <numbers>
#include <numeric>

namespace gaittrust {

bool parse_pose_relation(const std::string& name, PoseRelation* out) {
  static const std::pair<const char*, PoseRelation> kNames[] = {
      {"trans_part", PoseRelation::translation_part},
      {"rot_part", PoseRelation::rotation_part},
      {"full", PoseRelation::full_transformation},
      {"angle_rad", PoseRelation::rotation_angle_rad},
      {"angle_deg", PoseRelation::rotation_angle_deg},
      {"point_distance", PoseRelation::point_distance},
      {"point_distance_error_ratio", PoseRelation::point_distance_error_ratio}};
  for (const auto& [n, r] : kNames) {
    if (name == n) {
      *out = r;
      return true;
    }
  }
  return false;
}

ErrorStatistics error_statistics(const std::vector<double>& e) {
  ErrorStatistics s;
  if (e.empty()) {
    return s;
  }
  const auto n = static_cast<double>(e.size());
  double sum = 0.0, sse = 0.0;
  for (double v : e) {
    sum += v;
    sse += v * v;
  }
  s.mean = sum / n;
  s.sse = sse;
  s.rmse = std::sqrt(sse / n);
  double var = 0.0;
  for (double v : e) {
    var += (v - s.mean) * (v - s.mean);
  }
  s.std = std::sqrt(var / n);  // np.std: ddof = 0
  std::vector<double> sorted = e;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t m = sorted.size();
  s.median = m % 2 ? sorted[m / 2] : 0.5 * (sorted[m / 2 - 1] + sorted[m / 2]);
  s.min = sorted.front();
  s.max = sorted.back();
  return s;
}

namespace {

using Pairs = std::vector<std::pair<std::size_t, std::size_t>>;

// evo's matching_time_indices: for each stamp of `shorter`, the first stamp of `longer` (shifted
// by offset) with the smallest |difference|, taken when that is <= max_diff.
Pairs nearest(const Trajectory& shorter, const Trajectory& longer, double max_diff, double offset) {
  Pairs out;
  const auto& lp = longer.poses;
  for (std::size_t i = 0; i < shorter.poses.size(); ++i) {
    const double t = shorter.poses[i].timestamp_s;
    // The stamps are increasing, so the nearest is next to the first shifted stamp >= t.
    const auto it = std::lower_bound(
        lp.begin(), lp.end(), t,
        [offset](const StampedPose& p, double value) { return p.timestamp_s + offset < value; });
    std::size_t best = static_cast<std::size_t>(it - lp.begin());
    double best_diff = best < lp.size() ? std::fabs(lp[best].timestamp_s + offset - t) : INFINITY;
    if (best > 0) {
      const double d = std::fabs(lp[best - 1].timestamp_s + offset - t);
      if (d <= best_diff) {  // argmin keeps the first of equal differences
        best_diff = d;
        --best;
      }
    }
    if (best < lp.size() && best_diff <= max_diff) {
      out.emplace_back(i, best);
    }
  }
  return out;
}

Eigen::Matrix4d matrix_of(const StampedPose& p) {
  return p.isometry().matrix();
}

// Applies s, then (R, t), to a pose: evo's traj.scale(s) then traj.transform(se3(R, t)).
StampedPose transformed(const StampedPose& p, const Similarity& a) {
  StampedPose out = p;
  out.position = a.rotation * (a.scale * p.position) + a.translation;
  out.orientation = Eigen::Quaterniond(a.rotation * p.orientation.toRotationMatrix()).normalized();
  return out;
}

std::vector<double> accumulated_distances(const std::vector<StampedPose>& poses) {
  std::vector<double> d(poses.size(), 0.0);
  for (std::size_t i = 1; i < poses.size(); ++i) {
    d[i] = d[i - 1] + (poses[i - 1].position - poses[i].position).norm();
  }
  return d;
}

double rotation_angle_rad(const Eigen::Matrix3d& r) {
  return std::fabs(Eigen::AngleAxisd(Eigen::Quaterniond(r).normalized()).angle());
}

std::string unit_of(PoseRelation r) {
  switch (r) {
    case PoseRelation::translation_part:
    case PoseRelation::point_distance:
      return "m";
    case PoseRelation::rotation_angle_deg:
      return "deg";
    case PoseRelation::rotation_angle_rad:
      return "rad";
    case PoseRelation::point_distance_error_ratio:
      return "%";
    default:
      return "unit-less";
  }
}

std::string relation_text(PoseRelation r) {
  switch (r) {
    case PoseRelation::translation_part:
      return "translation part";
    case PoseRelation::rotation_part:
      return "rotation part";
    case PoseRelation::full_transformation:
      return "full transformation";
    case PoseRelation::rotation_angle_rad:
      return "rotation angle in radians";
    case PoseRelation::rotation_angle_deg:
      return "rotation angle in degrees";
    case PoseRelation::point_distance:
      return "point distance";
    case PoseRelation::point_distance_error_ratio:
      return "point distance error ratio";
  }
  return "";
}

// The error of one pose-error matrix E under a relation (not the point-distance ones).
double error_of(const Eigen::Matrix4d& e, PoseRelation r) {
  switch (r) {
    case PoseRelation::translation_part:
      return e.block<3, 1>(0, 3).norm();
    case PoseRelation::rotation_part:
      return (e.block<3, 3>(0, 0) - Eigen::Matrix3d::Identity()).norm();
    case PoseRelation::full_transformation:
      return (e - Eigen::Matrix4d::Identity()).norm();
    case PoseRelation::rotation_angle_rad:
      return rotation_angle_rad(e.block<3, 3>(0, 0));
    case PoseRelation::rotation_angle_deg:
      return rotation_angle_rad(e.block<3, 3>(0, 0)) * 180.0 / std::numbers::pi;
    default:
      return 0.0;
  }
}

// Synchronised copies of both trajectories (evo's associate_trajectories for stamped files; KITTI
// files pose by pose, of equal length), then the alignment applied to the estimate.
struct Synced {
  Trajectory ref, est;
  std::size_t matched = 0, max_pairs = 0;
  std::optional<Eigen::Matrix4d> alignment;
};

Synced synchronise_and_align(const Trajectory& ref, const Trajectory& est, const EvoOptions& o) {
  if (o.align && o.align_origin) {
    throw InputError("--align_origin", "",
                     "expected either -a/--align or --align_origin, not both");
  }
  Synced s;
  s.ref.stamped = s.est.stamped = ref.stamped && est.stamped;
  if (ref.stamped && est.stamped) {
    const bool est_longer = est.poses.size() > ref.poses.size();
    const Pairs p = est_longer ? nearest(ref, est, o.t_max_diff_s, o.t_offset_s)
                               : nearest(est, ref, o.t_max_diff_s, -o.t_offset_s);
    s.max_pairs = std::min(ref.poses.size(), est.poses.size());
    for (const auto& [short_i, long_i] : p) {
      s.ref.poses.push_back(ref.poses[est_longer ? short_i : long_i]);
      s.est.poses.push_back(est.poses[est_longer ? long_i : short_i]);
    }
    s.matched = p.size();
    if (p.empty()) {
      throw InputError(o.est_name, "",
                       "expected matching time stamps with " + o.ref_name +
                           " (found none with "
                           "max. time diff " +
                           io::format_python_float(o.t_max_diff_s) + " s and time offset " +
                           io::format_python_float(o.t_offset_s) + " s)");
    }
  } else if (!ref.stamped && !est.stamped) {
    if (ref.poses.size() != est.poses.size()) {
      throw InputError(o.est_name, "",
                       "expected as many poses as " + o.ref_name + " (" +
                           std::to_string(ref.poses.size()) + "), got " +
                           std::to_string(est.poses.size()));
    }
    s.ref = ref;
    s.est = est;
    s.matched = s.max_pairs = ref.poses.size();
  } else {
    throw InputError(ref.stamped ? o.est_name : o.ref_name, "",
                     "expected both files with time stamps (TUM or EuRoC) or both KITTI");
  }
  s.ref.stamped = s.est.stamped = ref.stamped;
  if (o.align || o.correct_scale) {
    const std::size_t n =
        o.n_to_align < 0
            ? s.est.poses.size()
            : std::min<std::size_t>(static_cast<std::size_t>(o.n_to_align), s.est.poses.size());
    if (n < 3) {
      throw InputError(o.est_name, "",
                       "expected at least 3 associated poses to align, got " + std::to_string(n));
    }
    std::vector<Eigen::Vector3d> from, to;
    for (std::size_t i = 0; i < n; ++i) {
      from.push_back(s.est.poses[i].position);
      to.push_back(s.ref.poses[i].position);
    }
    const bool with_scale = o.correct_scale;
    const Similarity a = umeyama(from, to, with_scale);
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.block<3, 3>(0, 0) = a.scale * a.rotation;
    m.block<3, 1>(0, 3) = a.translation;
    s.alignment = m;
    Similarity applied = a;
    if (o.correct_scale && !o.align) {  // evo's only_scale: the scale, not the pose
      applied.rotation.setIdentity();
      applied.translation.setZero();
    }
    for (auto& p : s.est.poses) {
      p = transformed(p, applied);
    }
  }
  if (o.align_origin) {
    const Eigen::Isometry3d t =
        s.ref.poses.front().isometry() * s.est.poses.front().isometry().inverse();
    s.alignment = t.matrix();
    for (auto& p : s.est.poses) {
      p = stamped_pose(p.timestamp_s, t * p.isometry());
    }
  }
  return s;
}

std::string alignment_title(const EvoOptions& o) {
  std::string t;
  const bool only_scale = o.correct_scale && !o.align;
  if (o.align && !o.correct_scale) {
    t += "\n(with SE(3) Umeyama alignment)";
  } else if (o.align && o.correct_scale) {
    t += "\n(with Sim(3) Umeyama alignment)";
  } else if (only_scale) {
    t += "\n(scale corrected)";
  } else if (!o.align_origin) {
    t += "\n(not aligned)";
  }
  if ((o.align || o.correct_scale) && o.n_to_align != -1) {
    t += " (aligned poses: " + std::to_string(o.n_to_align) + ")";
  }
  if (o.align_origin) {
    t += "\n(with origin alignment)";
  }
  return t;
}

void time_arrays(EvoResult& r, bool skip_first) {
  if (!r.stamped) {
    return;
  }
  const auto& est = r.estimate.poses;
  const auto dref = accumulated_distances(r.reference.poses);
  const auto dest = accumulated_distances(est);
  for (std::size_t i = skip_first ? 1 : 0; i < est.size(); ++i) {
    r.timestamps.push_back(est[i].timestamp_s);
    r.seconds_from_start.push_back(est[i].timestamp_s - est.front().timestamp_s);
    r.distances_from_start.push_back(dref[i]);
    r.distances.push_back(dest[i]);
  }
}

// evo's filters: index pairs (i, j) of the poses delta apart.
Pairs delta_pairs(const std::vector<StampedPose>& poses, const EvoOptions& o) {
  Pairs out;
  const std::size_t n = poses.size();
  if (o.delta_unit == DeltaUnit::frames) {
    const auto d = static_cast<std::size_t>(o.delta);
    if (o.all_pairs) {
      for (std::size_t i = 0; i + d < n; ++i) {
        out.emplace_back(i, i + d);
      }
    } else {
      for (std::size_t i = 0; i + d < n; i += d) {
        out.emplace_back(i, i + d);
      }
    }
    return out;
  }
  const double tol = o.delta * o.delta_tol;
  if (o.delta_unit == DeltaUnit::meters) {
    if (o.all_pairs) {
      const auto dist = accumulated_distances(poses);
      for (std::size_t i = 0; i + 1 < n; ++i) {
        std::size_t best = i + 1;
        for (std::size_t j = i + 1; j < n; ++j) {
          if (std::fabs(dist[j] - dist[i] - o.delta) < std::fabs(dist[best] - dist[i] - o.delta)) {
            best = j;
          }
        }
        if (std::fabs(dist[best] - dist[i] - o.delta) <= tol) {
          out.emplace_back(i, best);
        }
      }
    } else {
      std::vector<std::size_t> ids;
      double path = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        path += (poses[i].position - poses[i == 0 ? 0 : i - 1].position).norm();
        if (path >= o.delta) {
          ids.push_back(i);
          path = 0.0;
        }
      }
      for (std::size_t k = 0; k + 1 < ids.size(); ++k) {
        out.emplace_back(ids[k], ids[k + 1]);
      }
    }
    return out;
  }
  // Angles: evo's filter_pairs_by_angle.
  const double to_rad = o.delta_unit == DeltaUnit::degrees ? std::numbers::pi / 180.0 : 1.0;
  const double delta = o.delta * to_rad, tol_rad = tol * to_rad;
  auto angle = [&](std::size_t i, std::size_t j) {
    return rotation_angle_rad(poses[i].orientation.toRotationMatrix().transpose() *
                              poses[j].orientation.toRotationMatrix());
  };
  if (o.all_pairs) {
    for (std::size_t i = 0; i + 1 < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        const double a = angle(i, j);
        if (delta - tol_rad <= a && a <= delta + tol_rad) {
          out.emplace_back(i, j);
        }
      }
    }
  } else {
    double acc = 0.0;
    std::size_t start = 0;
    for (std::size_t i = 0; i + 1 < n; ++i) {
      acc += angle(i, i + 1);
      if (acc >= delta) {
        out.emplace_back(start, i + 1);
        acc = 0.0;
        start = i + 1;
      }
    }
  }
  return out;
}

}  // namespace

Pairs associate_nearest(const Trajectory& ref, const Trajectory& est, double max_diff_s,
                        double offset_s) {
  if (est.poses.size() > ref.poses.size()) {
    return nearest(ref, est, max_diff_s, offset_s);
  }
  Pairs p = nearest(est, ref, max_diff_s, -offset_s);
  for (auto& [a, b] : p) {
    std::swap(a, b);
  }
  return p;
}

EvoResult evo_ape(const Trajectory& ref, const Trajectory& est, const EvoOptions& o) {
  if (o.relation == PoseRelation::point_distance_error_ratio) {
    throw InputError("-r", "",
                     "expected an APE pose relation (point_distance_error_ratio is RPE's)");
  }
  Synced s = synchronise_and_align(ref, est, o);
  EvoResult r;
  r.unit = unit_of(o.relation);
  r.title = "APE w.r.t. " + relation_text(o.relation) + " (" + r.unit + ")" + alignment_title(o);
  r.label = "APE (" + r.unit + ")";
  r.alignment = s.alignment;
  r.matched = s.matched;
  r.max_pairs = s.max_pairs;
  r.stamped = s.ref.stamped;
  r.error.reserve(s.est.poses.size());
  for (std::size_t i = 0; i < s.est.poses.size(); ++i) {
    if (o.relation == PoseRelation::translation_part ||
        o.relation == PoseRelation::point_distance) {
      r.error.push_back((s.est.poses[i].position - s.ref.poses[i].position).norm());
    } else {
      // evo's ape_base(x_t, x_t_star) = x_t^-1 x_t_star, estimate first.
      const Eigen::Matrix4d e = matrix_of(s.est.poses[i]).inverse() * matrix_of(s.ref.poses[i]);
      r.error.push_back(error_of(e, o.relation));
    }
  }
  r.stats = error_statistics(r.error);
  r.reference = std::move(s.ref);
  r.estimate = std::move(s.est);
  time_arrays(r, false);
  return r;
}

EvoResult evo_rpe(const Trajectory& ref, const Trajectory& est, const EvoOptions& o) {
  if (!(o.delta >= 0) || !std::isfinite(o.delta)) {
    throw InputError("--delta", "", "expected a positive number");
  }
  if (o.delta_unit == DeltaUnit::frames && (o.delta != std::floor(o.delta) || o.delta < 1)) {
    throw InputError("--delta", "", "expected a whole number of frames >= 1 for --delta_unit f");
  }
  if ((o.delta_unit == DeltaUnit::degrees && o.delta > 180.0) ||
      (o.delta_unit == DeltaUnit::radians && o.delta > std::numbers::pi)) {
    throw InputError("--delta", "", "expected a delta angle within [0, 180] deg ([0, pi] rad)");
  }
  Synced s = synchronise_and_align(ref, est, o);
  EvoResult r;
  r.unit = unit_of(o.relation);
  static const char* kUnitNames[] = {"frames", "m", "deg", "rad"};
  const std::string delta_text = o.delta_unit == DeltaUnit::frames
                                     ? std::to_string(static_cast<long long>(o.delta))
                                     : io::format_python_float(o.delta);
  r.title = "RPE w.r.t. " + relation_text(o.relation) + " (" + r.unit +
            ")\nfor delta = " + delta_text + " (" + kUnitNames[static_cast<int>(o.delta_unit)] +
            ")" + (o.all_pairs ? " using all pairs" : " using consecutive pairs") +
            alignment_title(o);
  r.label = "RPE (" + r.unit + ")";
  r.alignment = s.alignment;
  r.matched = s.matched;
  r.max_pairs = s.max_pairs;
  r.stamped = s.ref.stamped;
  const Pairs pairs = delta_pairs(o.pairs_from_reference ? s.ref.poses : s.est.poses, o);
  if (pairs.empty()) {
    throw InputError("--delta", "",
                     "expected a delta that gives pose pairs: delta = " + delta_text + " (" +
                         kUnitNames[static_cast<int>(o.delta_unit)] +
                         ") gives none; try a lower value or a less strict tolerance");
  }
  std::vector<std::size_t> ends;  // evo's delta_ids: j of each pair
  for (const auto& [i, j] : pairs) {
    const auto& qi = s.ref.poses[i];
    const auto& qj = s.ref.poses[j];
    const auto& pi = s.est.poses[i];
    const auto& pj = s.est.poses[j];
    if (o.relation == PoseRelation::point_distance ||
        o.relation == PoseRelation::point_distance_error_ratio) {
      const double dr = (qi.position - qj.position).norm();
      const double de = (pi.position - pj.position).norm();
      if (o.relation == PoseRelation::point_distance_error_ratio) {
        if (dr == 0.0) {
          continue;  // evo ignores zero divisions (with a warning)
        }
        r.error.push_back(std::fabs(dr - de) / dr * 100.0);
      } else {
        r.error.push_back(std::fabs(dr - de));
      }
    } else {
      const Eigen::Matrix4d q_rel = matrix_of(qi).inverse() * matrix_of(qj);
      const Eigen::Matrix4d p_rel = matrix_of(pi).inverse() * matrix_of(pj);
      r.error.push_back(error_of(q_rel.inverse() * p_rel, o.relation));
    }
    ends.push_back(j);
  }
  if (r.error.empty()) {
    throw InputError("--delta", "", "expected pose pairs with a reference distance above 0");
  }
  r.stats = error_statistics(r.error);
  // As evo: the trajectories reduced to the first pose and each pair's end.
  for (Trajectory* t : {&s.ref, &s.est}) {
    std::vector<StampedPose> kept{t->poses.front()};
    for (std::size_t j : ends) {
      kept.push_back(t->poses[j]);
    }
    t->poses = std::move(kept);
  }
  r.reference = std::move(s.ref);
  r.estimate = std::move(s.est);
  time_arrays(r, true);
  return r;
}

}  // namespace gaittrust
