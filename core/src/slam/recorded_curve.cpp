// The recorded curve (conventions.md 15): each recorded cycle resampled at the bins' phases by
// interpolating the poses in the unwrapped phase, then averaged over the cycles.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/model/pose.hpp>
#include <gaittrust/slam/recorded_curve.hpp>
#include <gaittrust/text/number_format.hpp>
#include <limits>
#include <numbers>
#include <optional>

namespace gaittrust {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
// Travel over a cycle shorter than this gives no direction (a robot turning in place).
constexpr double kMinTravel_m = 1e-6;
// Bound on the resampling work (cycles x bins), so a long log with many bins cannot hang.
constexpr double kMaxResamples = 4e8;

// The unwrapped phase at t, linear between the log's rows; none outside its span.
std::optional<double> unwrapped_phase_at(const PhaseLog& log, double t) {
  const auto& ts = log.timestamp_s;
  if (ts.empty() || !(t >= ts.front() && t <= ts.back())) {
    return std::nullopt;
  }
  const auto it = std::upper_bound(ts.begin(), ts.end(), t);
  if (it == ts.end()) {
    return log.unwrapped_phase.back();
  }
  const auto i = static_cast<std::size_t>(it - ts.begin());
  const double f = (t - ts[i - 1]) / (ts[i] - ts[i - 1]);
  return log.unwrapped_phase[i - 1] + f * (log.unwrapped_phase[i] - log.unwrapped_phase[i - 1]);
}

// The recording as a function of the unwrapped phase u (increasing), interpolated between poses:
// positions linearly, orientations by slerp, times linearly.
class PhaseTrack {
 public:
  std::vector<double> u, t;
  std::vector<Eigen::Vector3d> p;
  std::vector<Eigen::Quaterniond> q;

  double first() const { return u.front(); }
  double last() const { return u.back(); }
  bool covers(double x) const { return x >= u.front() && x <= u.back(); }

  // The segment [u[k], u[k+1]] holding x (covers(x)); `hint` starts the search (x only grows).
  std::size_t segment(double x, std::size_t& hint) const {
    if (hint + 1 >= u.size() || u[hint] > x) {
      hint = 0;
    }
    while (hint + 2 < u.size() && u[hint + 1] <= x) {
      ++hint;
    }
    return hint;
  }
  double fraction(std::size_t k, double x) const { return (x - u[k]) / (u[k + 1] - u[k]); }
  Eigen::Vector3d position(double x, std::size_t& hint) const {
    const std::size_t k = segment(x, hint);
    // Weighted, not p[k] + f (p[k+1] - p[k]): that difference overflows for far-apart positions.
    const double f = fraction(k, x);
    return (1.0 - f) * p[k] + f * p[k + 1];
  }
  Eigen::Quaterniond orientation(double x, std::size_t& hint) const {
    const std::size_t k = segment(x, hint);
    return q[k].slerp(fraction(k, x), q[k + 1]);
  }
  double time(double x, std::size_t& hint) const {
    const std::size_t k = segment(x, hint);
    return t[k] + fraction(k, x) * (t[k + 1] - t[k]);
  }
};

// The rotation angle between two unit quaternions, precise for small angles.
double rotation_angle_rad(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const Eigen::Quaterniond d = a.conjugate() * b;
  return 2.0 * std::atan2(d.vec().norm(), std::fabs(d.w()));
}

PhaseTrack track_of(const Trajectory& sensor, const PhaseLog& log, const std::string& source) {
  PhaseTrack tr;
  for (const StampedPose& pose : sensor.poses) {
    const auto u = unwrapped_phase_at(log, pose.timestamp_s);
    if (!u) {
      continue;
    }
    tr.u.push_back(*u);
    tr.t.push_back(pose.timestamp_s);
    tr.p.push_back(pose.position);
    tr.q.push_back(pose.orientation.normalized());
  }
  if (tr.u.size() < 2) {
    throw InputError(source, "",
                     "expected at least two poses inside the phase log's time span, got " +
                         std::to_string(tr.u.size()));
  }
  // A phase running backwards (a negative temporal frequency) is read in the other order, so u
  // grows along the track; the phase values, and so the bins, stay what the log says.
  if (tr.u.back() < tr.u.front()) {
    std::reverse(tr.u.begin(), tr.u.end());
    std::reverse(tr.t.begin(), tr.t.end());
    std::reverse(tr.p.begin(), tr.p.end());
    std::reverse(tr.q.begin(), tr.q.end());
  }
  // Poses at an unchanged phase (a pause) add nothing to a function of the phase: the first is
  // kept. A phase that turns back is an error: the recording is then no function of the phase.
  std::size_t kept = 1;
  for (std::size_t k = 1; k < tr.u.size(); ++k) {
    if (tr.u[k] == tr.u[kept - 1]) {
      continue;
    }
    if (tr.u[k] < tr.u[kept - 1]) {
      throw InputError(source, "",
                       "expected the phase to advance one way over the whole recording; it "
                       "turns back at t = " +
                           io::format_number(tr.t[k]) + " s");
    }
    tr.u[kept] = tr.u[k];
    tr.t[kept] = tr.t[k];
    tr.p[kept] = tr.p[k];
    tr.q[kept] = tr.q[k];
    ++kept;
  }
  tr.u.resize(kept);
  tr.t.resize(kept);
  tr.p.resize(kept);
  tr.q.resize(kept);
  if (kept < 2) {
    throw InputError(source, "", "expected the phase to advance during the recording");
  }
  return tr;
}

// Reference frames (a chassis) as a function of time: orientations by slerp between the poses
// around t; none outside their span.
class FrameTrack {
 public:
  FrameTrack(const Trajectory& frames, const std::string& source) {
    std::vector<StampedPose> poses = frames.poses;
    std::stable_sort(poses.begin(), poses.end(), [](const StampedPose& a, const StampedPose& b) {
      return a.timestamp_s < b.timestamp_s;
    });
    for (const StampedPose& p : poses) {
      if (t_.empty() || p.timestamp_s > t_.back()) {
        t_.push_back(p.timestamp_s);
        q_.push_back(p.orientation.normalized());
      }
    }
    if (t_.size() < 2) {
      throw InputError(source, "",
                       "expected at least two reference poses at different times, got " +
                           std::to_string(t_.size()));
    }
  }
  std::optional<Eigen::Quaterniond> at(double t) const {
    if (!(t >= t_.front() && t <= t_.back())) {
      return std::nullopt;
    }
    const auto it = std::upper_bound(t_.begin(), t_.end(), t);
    const std::size_t k =
        it == t_.end() ? t_.size() - 2 : static_cast<std::size_t>(it - t_.begin()) - 1;
    return q_[k].slerp((t - t_[k]) / (t_[k + 1] - t_[k]), q_[k + 1]);
  }

 private:
  std::vector<double> t_;
  std::vector<Eigen::Quaterniond> q_;
};

// The sensor's orientation at u: in the world, or relative to the reference frames at its time
// (none where they do not reach).
std::optional<Eigen::Quaterniond> orientation_at(const PhaseTrack& tr, const FrameTrack* frames,
                                                 double u, std::size_t& hint) {
  const Eigen::Quaterniond q = tr.orientation(u, hint);
  if (!frames) {
    return q;
  }
  const auto frame = frames->at(tr.time(u, hint));
  if (!frame) {
    return std::nullopt;
  }
  return frame->conjugate() * q;
}

}  // namespace

bool RecordedCurve::complete() const {
  return !bins.empty() && std::all_of(bins.begin(), bins.end(), [](const RecordedBin& b) {
    return b.cycles > 0 && b.speed_cycles > 0;
  });
}

DeviationCurve RecordedCurve::as_curve() const {
  DeviationCurve c;
  c.samples = static_cast<int>(bins.size());
  c.temporal_freq_rad_s = 2.0 * std::numbers::pi * cycles_per_s;
  for (const RecordedBin& b : bins) {
    c.deviation_deg.push_back(b.deviation_deg);
    c.angular_speed_rad_cycle.push_back(b.angular_speed_deg_s / cycles_per_s / kDegPerRad);
  }
  return c;
}

RecordedCurve compute_recorded_curve(const Trajectory& sensor, const PhaseLog& log,
                                     const RecordedCurveOptions& options, const std::string& source,
                                     const std::string& reference_source) {
  const PhaseTrack tr = track_of(sensor, log, source);
  std::optional<FrameTrack> frame_track;
  if (options.reference_frames && options.reference_axis) {
    frame_track.emplace(*options.reference_frames, reference_source);
  }
  const FrameTrack* frames = frame_track ? &*frame_track : nullptr;
  const int s = options.bins;
  RecordedCurve out;
  out.poses_used = static_cast<long long>(tr.u.size());
  out.cycles = tr.last() - tr.first();
  out.cycles_per_s = out.cycles / std::fabs(tr.t.back() - tr.t.front());
  if (!(std::isfinite(out.cycles_per_s) && out.cycles_per_s > 0.0)) {
    throw InputError(source, "", "expected the poses to span some time and some phase");
  }
  const double first_cycle = std::floor(tr.first()), last_cycle = std::floor(tr.last());
  if ((last_cycle - first_cycle + 1.0) * s > kMaxResamples) {
    throw InputError(source, "",
                     "expected at most " + io::format_number(kMaxResamples) +
                         " cycles x bins, got " + io::format_number(last_cycle - first_cycle + 1) +
                         " cycles x " + std::to_string(s) + " bins");
  }
  std::vector<double> sum(static_cast<std::size_t>(s), 0.0), speed_sum(sum);
  out.bins.assign(static_cast<std::size_t>(s), RecordedBin{});
  const bool travel = !options.reference_axis;
  std::size_t h_here = 0, h_next = 0, h_back = 0, h_ahead = 0;
  for (double c = first_cycle; c <= last_cycle; c += 1.0) {
    for (int i = 0; i < s; ++i) {
      const double u = c + static_cast<double>(i) / s;
      if (!tr.covers(u)) {
        continue;
      }
      RecordedBin& bin = out.bins[static_cast<std::size_t>(i)];
      const auto here = orientation_at(tr, frames, u, h_here);
      if (!here) {
        continue;
      }
      const Eigen::Quaterniond q = *here;
      // The speed: the rotation over the step to the next bin, per cycle, at the average rate.
      const double u_next = c + static_cast<double>(i + 1) / s;
      const auto next =
          tr.covers(u_next) ? orientation_at(tr, frames, u_next, h_next) : std::nullopt;
      if (next) {
        const double angle = rotation_angle_rad(q, *next);
        speed_sum[static_cast<std::size_t>(i)] += angle * kDegPerRad * s * out.cycles_per_s;
        ++bin.speed_cycles;
      }
      Eigen::Vector3d reference;
      if (travel) {
        // The surrounding cycle, centred on u: the periodic sway cancels over a whole cycle.
        if (!tr.covers(u - 0.5) || !tr.covers(u + 0.5)) {
          continue;
        }
        const Eigen::Vector3d d = tr.position(u + 0.5, h_ahead) - tr.position(u - 0.5, h_back);
        if (!std::isfinite(d.norm())) {
          std::size_t h = 0;
          throw InputError(source, "",
                           "expected positions a finite distance apart, got a travel over the "
                           "cycle around t = " +
                               io::format_number(tr.time(u, h)) +
                               " s too large for double precision; give a fixed --reference axis");
        }
        if (!(d.norm() > kMinTravel_m)) {
          std::size_t h = 0;
          throw InputError(source, "",
                           "expected the sensor to travel over the cycle around t = " +
                               io::format_number(tr.time(u, h)) + " s, it moved " +
                               io::format_number(d.norm()) + " m; give a fixed --reference axis");
        }
        reference = d.normalized();
      } else {
        reference = *options.reference_axis;
      }
      const double dev = angle_between_deg(q * options.sensor_axis, reference);
      sum[static_cast<std::size_t>(i)] += dev;
      bin.deviation_min_deg = bin.cycles == 0 ? dev : std::min(bin.deviation_min_deg, dev);
      bin.deviation_max_deg = bin.cycles == 0 ? dev : std::max(bin.deviation_max_deg, dev);
      ++bin.cycles;
    }
  }
  bool any_speed = false;
  for (std::size_t i = 0; i < out.bins.size(); ++i) {
    RecordedBin& b = out.bins[i];
    if (b.cycles > 0) {
      b.deviation_deg = std::clamp(sum[i] / b.cycles, b.deviation_min_deg, b.deviation_max_deg);
    }
    if (b.speed_cycles > 0) {
      b.angular_speed_deg_s = speed_sum[i] / b.speed_cycles;
      any_speed = true;
    }
  }
  if (!any_speed) {
    throw InputError(source, "",
                     "expected the poses to span at least one bin step (1/" + std::to_string(s) +
                         " of a cycle), they span " + io::format_number(out.cycles));
  }
  return out;
}

}  // namespace gaittrust
