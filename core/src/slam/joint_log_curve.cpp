#include <algorithm>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/model/pose.hpp>
#include <gaittrust/model/virtual_chassis.hpp>
#include <gaittrust/slam/joint_log_curve.hpp>
#include <gaittrust/slam/trajectory.hpp>
#include <gaittrust/text/number_format.hpp>
#include <limits>
#include <numbers>

namespace gaittrust {

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
// The autocorrelation looks at most this many resampled rows (about a minute at 100 Hz): enough
// cycles for any gait period a snake robot runs, and quadratic work stays well under a second.
constexpr std::size_t kMaxPeriodRows = 6000;
// A row is steady while its local joint variance is at least this share of the log's middle.
constexpr double kSteadyShare = 0.9;
constexpr int kAlignSteps = 720;
constexpr std::size_t kMaxAlignRows = 2000;
// --period's range: a gait cycle of a millisecond or of hours is a unit mistake.
constexpr double kMinPeriod_s = 1e-3;
constexpr double kMaxPeriod_s = 1e4;

double median(std::vector<double> v) {
  if (v.empty()) {
    return 0.0;
  }
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// The rows [first, last] of every joint on a uniform grid at the median time step, de-meaned.
std::vector<std::vector<double>> resampled(const JointLog& log, std::size_t first, std::size_t last,
                                           double& step_s) {
  std::vector<double> steps;
  for (std::size_t r = first + 1; r <= last; ++r) {
    steps.push_back(log.time_s[r] - log.time_s[r - 1]);
  }
  step_s = median(steps);
  const double span = log.time_s[last] - log.time_s[first];
  const double grid = span / step_s;  // may be huge (or inf) for absurdly small steps
  std::size_t n = grid < static_cast<double>(kMaxPeriodRows) ? static_cast<std::size_t>(grid) + 1
                                                             : kMaxPeriodRows + 1;
  double begin = log.time_s[first];
  if (n > kMaxPeriodRows) {  // the middle of the rows
    begin += 0.5 * (span - static_cast<double>(kMaxPeriodRows - 1) * step_s);
    n = kMaxPeriodRows;
  }
  std::vector<std::vector<double>> x(static_cast<std::size_t>(log.joints), std::vector<double>(n));
  std::size_t r = first;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = begin + static_cast<double>(i) * step_s;
    while (r + 1 < last && log.time_s[r + 1] < t) {
      ++r;
    }
    const double t0 = log.time_s[r], t1 = log.time_s[r + 1];
    const double w = std::clamp((t - t0) / (t1 - t0), 0.0, 1.0);
    const auto a = log.row(r), b = log.row(r + 1);
    for (int j = 0; j < log.joints; ++j) {
      x[static_cast<std::size_t>(j)][i] =
          (1.0 - w) * a[static_cast<std::size_t>(j)] + w * b[static_cast<std::size_t>(j)];
    }
  }
  for (auto& column : x) {
    double mean = 0.0;
    for (double v : column) {
      mean += v;
    }
    mean /= static_cast<double>(n);
    for (double& v : column) {
      v -= mean;
    }
  }
  return x;
}

// The rotation of the camera in the chassis frame, row by row (y continuous along the rows).
struct RowPoser {
  const RobotChain& chain;
  Eigen::Matrix3d mount;
  std::vector<double> alpha;
  std::vector<Eigen::Isometry3d> frames;
  std::vector<Eigen::Vector3d> points;
  std::optional<Eigen::Matrix3d> previous;

  RowPoser(const RobotChain& c, const CameraMount& m)
      : chain(c),
        mount(c.camera.rotation * m.rotation()),
        alpha(static_cast<std::size_t>(c.joint_count())),
        points(c.points.size()) {}

  // Q = V^T R_camera for joint positions q (the log holds the robot's own joint positions: the
  // chain's sign and offset are undone to get the gait's alpha that chain_frames maps back).
  Eigen::Matrix3d camera_in_chassis(std::span<const double> q) {
    for (std::size_t j = 0; j < alpha.size(); ++j) {
      alpha[j] = (q[j] - chain.joints[j].offset_rad) / chain.joints[j].sign;
    }
    chain_frames(chain, alpha, frames);
    for (std::size_t k = 0; k < points.size(); ++k) {
      const ChainPoint& p = chain.points[k];
      points[k] = frames[static_cast<std::size_t>(p.frame)] * p.offset_m;
    }
    const ChassisFrame v =
        virtual_chassis(points, frames[0].linear().col(0), previous ? &*previous : nullptr);
    previous = v.axes;
    return v.axes.transpose() * frames[static_cast<std::size_t>(chain.camera.frame)].linear() *
           mount;
  }
};

double rotation_angle_rad(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return 2.0 * std::asin(std::min(1.0, std::sqrt((a - b).squaredNorm() / 8.0)));
}

// Local variance of the joints, averaged over joints, in a window of width_s around each row.
std::vector<double> local_variance(const JointLog& log, double width_s) {
  const std::size_t n = log.rows();
  const auto joints = static_cast<std::size_t>(log.joints);
  std::vector<double> s1((n + 1) * joints, 0.0), s2((n + 1) * joints, 0.0);
  for (std::size_t r = 0; r < n; ++r) {
    const auto q = log.row(r);
    for (std::size_t j = 0; j < joints; ++j) {
      s1[(r + 1) * joints + j] = s1[r * joints + j] + q[j];
      s2[(r + 1) * joints + j] = s2[r * joints + j] + q[j] * q[j];
    }
  }
  std::vector<double> out(n);
  std::size_t lo = 0, hi = 0;
  for (std::size_t r = 0; r < n; ++r) {
    while (log.time_s[lo] < log.time_s[r] - 0.5 * width_s) {
      ++lo;
    }
    while (hi < n && log.time_s[hi] <= log.time_s[r] + 0.5 * width_s) {
      ++hi;
    }
    const double count = static_cast<double>(hi - lo);
    double var = 0.0;
    for (std::size_t j = 0; j < joints; ++j) {
      const double m = (s1[hi * joints + j] - s1[lo * joints + j]) / count;
      var += std::max(0.0, (s2[hi * joints + j] - s2[lo * joints + j]) / count - m * m);
    }
    out[r] = var / static_cast<double>(joints);
  }
  return out;
}

std::size_t row_at_or_after(const JointLog& log, double t) {
  return static_cast<std::size_t>(std::lower_bound(log.time_s.begin(), log.time_s.end(), t) -
                                  log.time_s.begin());
}

std::string seconds(double s) {
  return io::format_number(std::round(s * 1000.0) / 1000.0) + " s";
}

// The steady window: around the middle of the log, the rows whose local variance (over one
// period) stays at kSteadyShare of the middle half's, less half a period at each end (the
// variance window's reach into the ramps).
void find_window(const JointLog& log, double period_s, JointLogCurve& out) {
  const double t_first = log.time_s.front(), t_last = log.time_s.back();
  const std::vector<double> var = local_variance(log, period_s);
  const std::size_t mid_lo = row_at_or_after(log, t_first + 0.25 * (t_last - t_first));
  const std::size_t mid_hi = row_at_or_after(log, t_first + 0.75 * (t_last - t_first));
  const double ref = median(
      std::vector<double>(var.begin() + static_cast<std::ptrdiff_t>(mid_lo),
                          var.begin() + static_cast<std::ptrdiff_t>(std::max(mid_hi, mid_lo + 1))));
  if (!(ref > 1e-12)) {  // an RMS amplitude below a microradian
    throw InputError(log.source, "",
                     "expected joints that move, got none moving in the middle of the log");
  }
  const double floor = kSteadyShare * kSteadyShare * ref;  // a share of the RMS amplitude
  std::size_t first = (mid_lo + mid_hi) / 2, last = first;
  while (first > 0 && var[first - 1] >= floor) {
    --first;
  }
  while (last + 1 < log.rows() && var[last + 1] >= floor) {
    ++last;
  }
  const double begin = log.time_s[first] + (first > 0 ? 0.5 * period_s : 0.0);
  const double end = log.time_s[last] - (last + 1 < log.rows() ? 0.5 * period_s : 0.0);
  out.first_row = std::min(row_at_or_after(log, begin), log.rows() - 1);
  // The last row at or before `end` (none: the window is empty, first_row alone).
  const auto after_end = static_cast<std::size_t>(
      std::upper_bound(log.time_s.begin(), log.time_s.end(), end) - log.time_s.begin());
  out.last_row = after_end > out.first_row ? after_end - 1 : out.first_row;
  out.window_begin_s = log.time_s[out.first_row];
  out.window_end_s = log.time_s[out.last_row];
}

// The phase of `gait`'s phase 0 in the window: least squares of the log's joints against the
// gait's (through the chain's sign and offset), over kAlignSteps offsets, refined by a parabola.
double aligned_t0_s(const JointLog& log, const RobotChain& chain, const Gait& gait,
                    const JointLogCurve& w) {
  const std::size_t rows = w.last_row - w.first_row + 1;
  const std::size_t stride = std::max<std::size_t>(1, rows / kMaxAlignRows);
  std::vector<double> cost(kAlignSteps, 0.0);
  for (int k = 0; k < kAlignSteps; ++k) {
    const double shift = static_cast<double>(k) / kAlignSteps;
    for (std::size_t r = w.first_row; r <= w.last_row; r += stride) {
      const double phase = (log.time_s[r] - w.window_begin_s) / w.period_s + shift;
      const auto q = log.row(r);
      for (int j = 0; j < log.joints; ++j) {
        const ChainJoint& cj = chain.joints[static_cast<std::size_t>(j)];
        const double model =
            cj.sign * gait.joint_angle_rad(j, phase - std::floor(phase)) + cj.offset_rad;
        const double e = q[static_cast<std::size_t>(j)] - model;
        cost[static_cast<std::size_t>(k)] += e * e;
      }
    }
  }
  const auto best = static_cast<int>(std::min_element(cost.begin(), cost.end()) - cost.begin());
  const double prev = cost[static_cast<std::size_t>((best + kAlignSteps - 1) % kAlignSteps)];
  const double here = cost[static_cast<std::size_t>(best)];
  const double next = cost[static_cast<std::size_t>((best + 1) % kAlignSteps)];
  const double denom = prev - 2.0 * here + next;
  const double delta = denom > 0.0 ? std::clamp(0.5 * (prev - next) / denom, -0.5, 0.5) : 0.0;
  const double shift = (best + delta) / kAlignSteps;
  // phase(t) = (t - begin) / T + shift = (t - t0) / T.
  return w.window_begin_s - shift * w.period_s;
}

// The window's average period from a first estimate: the shift k T (k whole cycles) that best
// lays the window's last stretch onto its first (least squares over every joint), so a small
// error of the first estimate does not add up over a long log.
double refined_period_s(const JointLog& log, std::size_t first, std::size_t last, double period_s) {
  const double tb = log.time_s[first], te = log.time_s[last];
  const double stretch = std::min(4.0 * period_s, 0.25 * (te - tb));
  // Whole cycles such that every shift tried, (cycles +- 1/2) T, keeps the stretch in the window.
  const double cycles = std::floor((te - tb - stretch) / period_s - 0.5);
  if (cycles < 1.0) {
    return period_s;
  }
  const std::size_t a_end = row_at_or_after(log, tb + stretch);
  constexpr int kSteps = 200;
  std::vector<double> cost(kSteps + 1, 0.0);
  for (int k = 0; k <= kSteps; ++k) {
    const double shift = (cycles + (static_cast<double>(k) / kSteps - 0.5)) * period_s;
    std::size_t b = first, compared = 0;
    for (std::size_t r = first; r < a_end; ++r) {
      const double t = log.time_s[r] + shift;
      if (t > te) {
        break;
      }
      ++compared;
      while (b + 1 < last && log.time_s[b + 1] < t) {
        ++b;
      }
      const double w =
          std::clamp((t - log.time_s[b]) / (log.time_s[b + 1] - log.time_s[b]), 0.0, 1.0);
      const auto qa = log.row(r), q0 = log.row(b), q1 = log.row(b + 1);
      for (std::size_t j = 0; j < qa.size(); ++j) {
        const double e = qa[j] - ((1.0 - w) * q0[j] + w * q1[j]);
        cost[static_cast<std::size_t>(k)] += e * e;
      }
    }
    // The mean, so a shift that compares fewer rows is not favoured.
    cost[static_cast<std::size_t>(k)] =
        compared > 0 ? cost[static_cast<std::size_t>(k)] / static_cast<double>(compared)
                     : std::numeric_limits<double>::infinity();
  }
  const auto best = static_cast<int>(std::min_element(cost.begin(), cost.end()) - cost.begin());
  double delta = 0.0;
  if (best > 0 && best < kSteps) {
    const double prev = cost[static_cast<std::size_t>(best - 1)];
    const double here = cost[static_cast<std::size_t>(best)];
    const double next = cost[static_cast<std::size_t>(best + 1)];
    const double denom = prev - 2.0 * here + next;
    delta = denom > 0.0 ? std::clamp(0.5 * (prev - next) / denom, -0.5, 0.5) : 0.0;
  }
  const double shift = (cycles + ((best + delta) / kSteps - 0.5)) * period_s;
  return shift / cycles;
}

}  // namespace

std::optional<double> estimate_joint_log_period_s(const JointLog& log, std::size_t first,
                                                  std::size_t last) {
  if (last <= first + 2) {
    return std::nullopt;
  }
  double step_s = 0.0;
  const auto x = resampled(log, first, last, step_s);
  const std::size_t n = x.front().size();
  const std::size_t max_lag = n / 2;
  std::vector<double> r(max_lag + 1, 0.0);
  for (std::size_t lag = 0; lag <= max_lag; ++lag) {
    double s = 0.0;
    for (const auto& c : x) {
      for (std::size_t i = 0; i + lag < n; ++i) {
        s += c[i] * c[i + lag];
      }
    }
    r[lag] = s / static_cast<double>(n - lag);
  }
  if (!(r[0] > 0.0)) {
    return std::nullopt;  // no joint moves
  }
  std::size_t start = 1;
  while (start < max_lag && r[start] > 0.0) {
    ++start;  // past the central peak: the first zero crossing
  }
  double highest = 0.0;
  for (std::size_t lag = start + 1; lag < max_lag; ++lag) {
    if (r[lag] > r[lag - 1] && r[lag] >= r[lag + 1]) {
      highest = std::max(highest, r[lag]);
    }
  }
  if (!(highest > 0.2 * r[0])) {
    return std::nullopt;
  }
  for (std::size_t lag = start + 1; lag < max_lag; ++lag) {
    if (r[lag] > r[lag - 1] && r[lag] >= r[lag + 1] && r[lag] >= 0.9 * highest) {
      const double denom = r[lag - 1] - 2.0 * r[lag] + r[lag + 1];
      const double delta = denom < 0.0 ? 0.5 * (r[lag - 1] - r[lag + 1]) / denom : 0.0;
      return (static_cast<double>(lag) + std::clamp(delta, -0.5, 0.5)) * step_s;
    }
  }
  return std::nullopt;
}

JointLogCurve compute_joint_log_curve(const JointLog& log, const RobotChain& chain,
                                      const JointLogCurveOptions& options) {
  if (log.joints != chain.joint_count()) {
    throw InputError(log.source, "",
                     "expected " + std::to_string(chain.joint_count()) +
                         " joint columns (the robot's movable joints), got " +
                         std::to_string(log.joints));
  }
  JointLogCurve out;
  // A first period from the middle half (surely inside the gait), the window, then the period
  // over the whole window.
  const double t_first = log.time_s.front(), t_last = log.time_s.back();
  std::optional<double> period = options.period_s;
  if (!period && options.phase_log && options.phase_log->timestamp_s.size() >= 2) {
    const PhaseLog& p = *options.phase_log;  // its average rate
    const double turns = p.unwrapped_phase.back() - p.unwrapped_phase.front();
    if (turns > 0.0) {
      period = (p.timestamp_s.back() - p.timestamp_s.front()) / turns;
    }
  }
  if (!period) {
    period =
        estimate_joint_log_period_s(log, row_at_or_after(log, t_first + 0.25 * (t_last - t_first)),
                                    row_at_or_after(log, t_first + 0.75 * (t_last - t_first)));
    if (!period) {  // a short log: its middle half may hold less than two periods
      period = estimate_joint_log_period_s(log, 0, log.rows() - 1);
    }
    if (!period) {
      throw InputError(log.source, "",
                       "expected a repeating gait, found no period in the middle of the log "
                       "(give it: --period SECONDS, or --phase-log P)");
    }
  }
  find_window(log, *period, out);
  if (!options.period_s && !options.phase_log) {
    if (const auto p = estimate_joint_log_period_s(log, out.first_row, out.last_row)) {
      period = p;
    }
    period = refined_period_s(log, out.first_row, out.last_row, *period);
    out.period_estimated = true;
  }
  out.period_s = *period;
  if (!(out.period_s >= kMinPeriod_s && out.period_s <= kMaxPeriod_s)) {
    throw InputError(log.source, "",
                     "expected a period between " + io::format_number(kMinPeriod_s) + " and " +
                         io::format_number(kMaxPeriod_s) + " s, found " +
                         io::format_number(out.period_s) +
                         " s (are the times in seconds? --period SECONDS gives it)");
  }
  const double step_s =
      (log.time_s.back() - log.time_s.front()) / static_cast<double>(log.rows() - 1);
  if (out.period_s < 4.0 * step_s) {
    throw InputError(log.source, "",
                     "expected a period of at least 4 samples, got " +
                         io::format_number(out.period_s) + " s at a mean time step of " +
                         io::format_number(step_s) + " s");
  }
  const double cycles = (out.window_end_s - out.window_begin_s) / out.period_s;
  if (!(cycles >= 2.0)) {
    throw InputError(log.source, "",
                     "expected at least 2 cycles in the steady window, got " +
                         io::format_number(std::round(cycles * 100.0) / 100.0) + " (" +
                         seconds(out.window_begin_s) + " to " + seconds(out.window_end_s) +
                         " at a period of " + seconds(out.period_s) + "): record longer");
  }
  out.t0_s = options.gait ? aligned_t0_s(log, chain, *options.gait, out) : out.window_begin_s;
  auto phase_of = [&](double t) -> std::optional<double> {
    if (options.phase_log) {
      return options.phase_log->phase_at(t);
    }
    const double p = (t - out.t0_s) / out.period_s;
    return p - std::floor(p);
  };
  RowPoser poser(chain, options.camera_mount);
  std::vector<Eigen::Matrix3d> q(log.rows());
  for (std::size_t r = 0; r < log.rows(); ++r) {
    q[r] = poser.camera_in_chassis(log.row(r));
  }
  out.series.resize(log.rows());
  for (std::size_t r = 0; r < log.rows(); ++r) {
    const std::size_t a = r > 0 ? r - 1 : r, b = r + 1 < log.rows() ? r + 1 : r;
    JointLogSeriesRow& row = out.series[r];
    row.time_s = log.time_s[r];
    row.phase = phase_of(log.time_s[r]).value_or(std::nan(""));
    row.deviation_deg = angle_between_deg(Eigen::Vector3d::UnitX(), q[r].col(2));
    row.angular_speed_deg_s =
        rotation_angle_rad(q[a], q[b]) / (log.time_s[b] - log.time_s[a]) * kRadToDeg;
  }
  Trajectory camera;
  PhaseLog phase;
  for (std::size_t r = out.first_row; r <= out.last_row; ++r) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = q[r];
    camera.poses.push_back(stamped_pose(log.time_s[r], pose));
    if (!options.phase_log) {
      phase.append(log.time_s[r], (log.time_s[r] - out.t0_s) / out.period_s);
    }
  }
  RecordedCurveOptions ro;
  ro.sensor_axis = Eigen::Vector3d::UnitZ();     // the camera's axis
  ro.reference_axis = Eigen::Vector3d::UnitX();  // the chassis' long axis
  ro.bins = options.bins;
  out.curve = compute_recorded_curve(camera, options.phase_log ? *options.phase_log : phase, ro,
                                     log.source);
  if (options.phase_log) {
    if (!(out.curve.cycles >= 2.0)) {
      throw InputError(log.source, "",
                       "expected the phase log to cover at least 2 cycles of the steady window, "
                       "it covers " +
                           io::format_number(std::round(out.curve.cycles * 100.0) / 100.0));
    }
    out.period_s = 1.0 / out.curve.cycles_per_s;
  }
  return out;
}

}  // namespace gaittrust
