#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <gaittrust/error.hpp>
#include <gaittrust/slam/gait_fit.hpp>
#include <gaittrust/slam/joint_log_curve.hpp>
#include <numbers>
#include <string>

namespace gaittrust {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr int kMaxDetectedMultiplier = 8;

double wrap_angle(double a) {  // to (-pi, pi]
  a = std::remainder(a, kTwoPi);
  return a <= -kPi ? a + kTwoPi : a;
}

// The rows of a log inside [begin, end], as gait angles alpha = (q - offset) / sign, times from
// t_ref (Unix stamps would lose the phase's precision).
struct Window {
  double t_ref = 0.0;
  std::vector<double> t;      // seconds after t_ref
  std::vector<double> alpha;  // row-major, joints per row
  int joints = 0;
  double at(std::size_t row, int j) const {
    return alpha[row * static_cast<std::size_t>(joints) + static_cast<std::size_t>(j)];
  }
};

Window window_of(const JointLog& log, const RobotChain& chain, double begin, double end,
                 double t_ref) {
  Window w;
  w.t_ref = t_ref;
  w.joints = log.joints;
  for (std::size_t i = 0; i < log.rows(); ++i) {
    if (log.time_s[i] < begin || log.time_s[i] > end) {
      continue;
    }
    w.t.push_back(log.time_s[i] - t_ref);
    const auto q = log.row(i);
    for (int j = 0; j < log.joints; ++j) {
      const ChainJoint& cj = chain.joints[static_cast<std::size_t>(j)];
      w.alpha.push_back((q[static_cast<std::size_t>(j)] - cj.offset_rad) / cj.sign);
    }
  }
  return w;
}

struct Sinusoid {
  double offset = 0.0, amplitude = 0.0, phase = 0.0;
};

// x ~ c + a sin(w (t - t0)) + b cos(w (t - t0)) = c + R sin(w (t - t0) + p), least squares.
Sinusoid fit_sinusoid(const Window& d, int joint, double w, double t0) {
  Eigen::Matrix3d n = Eigen::Matrix3d::Zero();
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < d.t.size(); ++i) {
    const Eigen::Vector3d x(1.0, std::sin(w * (d.t[i] - t0)), std::cos(w * (d.t[i] - t0)));
    n += x * x.transpose();
    r += x * d.at(i, joint);
  }
  const Eigen::Vector3d c = n.ldlt().solve(r);
  return {c(0), std::hypot(c(1), c(2)), std::atan2(c(2), c(1))};
}

std::vector<int> joints_of(const Gait& g, WaveKind kind) {
  std::vector<int> out;
  for (int j = 0; j < g.robot.joints; ++j) {
    if (g.wave_of_joint(j) == kind) {
      out.push_back(j);
    }
  }
  return out;
}

// The multiplier k in 1..8 whose frequency k omega holds the most of the wave's motion; 1 for a
// wave that does not move (under 3 mrad at every k).
int detect_multiplier(const Window& d, const std::vector<int>& joints, double omega) {
  int best = 1;
  double best_energy = -1.0;
  for (int k = 1; k <= kMaxDetectedMultiplier; ++k) {
    double e = 0.0;
    for (int j : joints) {
      e += std::pow(fit_sinusoid(d, j, k * omega, 0.0).amplitude, 2);
    }
    if (e > 1.1 * best_energy) {  // a higher multiplier must be clearly better
      best = k;
      best_energy = e;
    }
  }
  const double still = 3e-3 * 3e-3 * static_cast<double>(joints.size());
  return best_energy > still ? best : 1;
}

// Start values of one wave from its joints' sinusoids at k omega (phase from t_ref): the phase
// step between the wave's joints (two modules) gives Omega up to pi, the branch nearest the
// --like gait's (else |Omega| <= pi/2; both are the same motion, conventions.md 20); the common
// phase c, the signed amplitudes along it regressed on m for A and the slope.
struct WaveStart {
  Wave wave;
  double phase_constant = 0.0;  // c: the wave's phase at n = 0, t = t_ref
  bool moves = false;
};

WaveStart wave_start(const Window& d, const std::vector<int>& joints, int k, double omega,
                     const Wave* like, double still_rad) {
  WaveStart s;
  s.wave.temporal_multiplier = k;
  std::vector<std::complex<double>> z;
  double offsets = 0.0, largest = 0.0;
  for (int j : joints) {
    const Sinusoid f = fit_sinusoid(d, j, k * omega, 0.0);
    z.push_back(std::polar(f.amplitude, f.phase));
    offsets += f.offset;
    largest = std::max(largest, f.amplitude);
  }
  s.wave.offset_rad = offsets / static_cast<double>(joints.size());
  s.moves = largest > still_rad;
  if (!s.moves) {
    return s;
  }
  std::complex<double> step = 0.0;
  for (std::size_t i = 1; i < z.size(); ++i) {
    step += z[i] * std::conj(z[i - 1]);
  }
  double omega_n = z.size() > 1 ? 0.5 * std::arg(step) : (like ? like->spatial_freq_rad : 0.0);
  if (like && z.size() > 1 &&
      std::fabs(wrap_angle(omega_n + kPi - like->spatial_freq_rad)) <
          std::fabs(wrap_angle(omega_n - like->spatial_freq_rad))) {
    omega_n = wrap_angle(omega_n + kPi);
  }
  s.wave.spatial_freq_rad = omega_n;
  std::complex<double> common = 0.0;
  for (std::size_t i = 0; i < z.size(); ++i) {
    common += z[i] * std::polar(1.0, -omega_n * (joints[i] + 1));
  }
  s.phase_constant = std::arg(common);
  // Signed amplitudes along the common phase, a straight line in m = i.
  double sm = 0.0, sa = 0.0, smm = 0.0, sma = 0.0;
  const double count = static_cast<double>(z.size());
  for (std::size_t i = 0; i < z.size(); ++i) {
    const double a =
        std::real(z[i] * std::polar(1.0, -(omega_n * (joints[i] + 1) + s.phase_constant)));
    const double m = static_cast<double>(i);
    sm += m;
    sa += a;
    smm += m * m;
    sma += m * a;
  }
  const double det = count * smm - sm * sm;
  s.wave.amplitude_slope_rad = det > 0.0 ? (count * sma - sm * sa) / det : 0.0;
  s.wave.amplitude_rad = (sa - s.wave.amplitude_slope_rad * sm) / count;
  return s;
}

// alpha_j(t) of the gait equation, t from t_ref: beta + (A + slope m) sin(Omega n + k omega
// (t - t0) + shift).
template <typename T>
T wave_angle(const T* wave, int k, int m, int n, T omega, T t, T t0, T shift) {
  return wave[0] + (wave[1] + wave[2] * static_cast<double>(m)) *
                       sin(wave[3] * static_cast<double>(n) +
                           static_cast<double>(k) * omega * (t - t0) + shift);
}

struct JointCost {
  double t, alpha;
  int k, m, n;
  template <typename T>
  bool operator()(const T* wave, const T* omega, const T* t0, const T* shift, T* r) const {
    r[0] = T(alpha) - wave_angle(wave, k, m, n, omega[0], T(t), t0[0], shift[0]);
    return true;
  }
};

// The fit's parameters: each wave's (beta, A, slope, Omega), omega, t0 (from t_ref), delta.
struct Parameters {
  double lateral[4], dorsal[4], omega, t0, delta, zero = 0.0;
};

void set_wave(double* p, const Wave& w) {
  p[0] = w.offset_rad;
  p[1] = w.amplitude_rad;
  p[2] = w.amplitude_slope_rad;
  p[3] = w.spatial_freq_rad;
}

Wave get_wave(const double* p, int k) {
  Wave w;
  w.offset_rad = p[0];
  w.amplitude_rad = p[1];
  w.amplitude_slope_rad = p[2];
  w.spatial_freq_rad = wrap_angle(p[3]);
  w.temporal_multiplier = k;
  return w;
}

// The gait's angle at joint j, t from t_ref, phase 0 at t0 (both from t_ref).
double model_angle(const Gait& g, int j, double t, double t0) {
  return g.joint_angle_rad(j, g.temporal_freq_rad_s * (t - t0) / kTwoPi);
}

double rms_residual(const Gait& g, const Window& d, double t0, int only_joint = -1) {
  double s = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < d.t.size(); ++i) {
    for (int j = 0; j < d.joints; ++j) {
      if (only_joint >= 0 && j != only_joint) {
        continue;
      }
      s += std::pow(d.at(i, j) - model_angle(g, j, d.t[i], t0), 2);
      ++count;
    }
  }
  return count ? std::sqrt(s / static_cast<double>(count)) : 0.0;
}

// Start values (conventions.md 20): the period from the log, each wave from its joints, t0 from
// the lateral wave's phase (the dorsal's when the lateral does not move), delta from the other.
Parameters start_values(const Window& d, const Gait& shape, double period_s, double t0_guess,
                        const Gait* like, const std::string& source, bool moves[2]) {
  Parameters p{};
  p.omega = kTwoPi / period_s;
  // A wave whose joints move less than 2 % of the log's largest motion (or 3 mrad: noise alone
  // projects to about 0.5 mrad over 1000 rows of 0.01 rad) is taken to stand still.
  double largest = 0.0;
  for (int j = 0; j < d.joints; ++j) {
    const bool lateral = shape.wave_of_joint(j) == WaveKind::lateral;
    const int k = lateral ? shape.lateral.temporal_multiplier : shape.dorsal.temporal_multiplier;
    largest = std::max(largest, fit_sinusoid(d, j, k * p.omega, 0.0).amplitude);
  }
  const double still = std::max(3e-3, 0.02 * largest);
  const WaveStart lat =
      wave_start(d, joints_of(shape, WaveKind::lateral), shape.lateral.temporal_multiplier, p.omega,
                 like ? &like->lateral : nullptr, still);
  const WaveStart dor =
      wave_start(d, joints_of(shape, WaveKind::dorsal), shape.dorsal.temporal_multiplier, p.omega,
                 like ? &like->dorsal : nullptr, still);
  if (!lat.moves && !dor.moves) {
    throw InputError(source, "", "expected joints that move in the steady window");
  }
  moves[0] = lat.moves;
  moves[1] = dor.moves;
  set_wave(p.lateral, lat.wave);
  set_wave(p.dorsal, dor.wave);
  const WaveStart& lead = lat.moves ? lat : dor;
  // lead: c = shift - k omega t0, with shift 0 (lateral) or delta (dorsal, like's or 0).
  const double lead_shift = lat.moves ? 0.0 : (like ? like->dorsal_phase_shift_rad : 0.0);
  const double cycle = kTwoPi / (lead.wave.temporal_multiplier * p.omega);
  const double t0 = (lead_shift - lead.phase_constant) / (lead.wave.temporal_multiplier * p.omega);
  p.t0 = t0 + cycle * std::round((t0_guess - t0) / cycle);
  p.delta = lat.moves
                ? wrap_angle(dor.phase_constant + dor.wave.temporal_multiplier * p.omega * p.t0)
                : lead_shift;
  return p;
}

void add_residuals(ceres::Problem& problem, const Window& d, const Gait& shape, Parameters& p) {
  for (std::size_t i = 0; i < d.t.size(); ++i) {
    for (int j = 0; j < d.joints; ++j) {
      const bool lateral = shape.wave_of_joint(j) == WaveKind::lateral;
      const int k = lateral ? shape.lateral.temporal_multiplier : shape.dorsal.temporal_multiplier;
      auto* cost = new ceres::AutoDiffCostFunction<JointCost, 1, 4, 1, 1, 1>(
          new JointCost{d.t[i], d.at(i, j), k, j / 2, j + 1});
      problem.AddResidualBlock(cost, nullptr, lateral ? p.lateral : p.dorsal, &p.omega, &p.t0,
                               lateral ? &p.zero : &p.delta);
    }
  }
  problem.SetParameterBlockConstant(&p.zero);
}

// What the data cannot decide is held: a wave that does not move (all but its offset), a wave
// of one joint (its slope and Omega), delta when either wave does not move.
void hold_undetermined(ceres::Problem& problem, const Gait& shape, Parameters& p,
                       const bool moves[2]) {
  double* waves[2] = {p.lateral, p.dorsal};
  const WaveKind kinds[2] = {WaveKind::lateral, WaveKind::dorsal};
  for (int w = 0; w < 2; ++w) {
    if (!problem.HasParameterBlock(waves[w])) {
      continue;
    }
    std::vector<int> held;
    if (!moves[w]) {
      held = {1, 2, 3};
    } else if (joints_of(shape, kinds[w]).size() < 2) {
      held = {2, 3};
    }
    if (!held.empty()) {
      problem.SetManifold(waves[w], new ceres::SubsetManifold(4, held));
    }
  }
  if ((!moves[0] || !moves[1]) && problem.HasParameterBlock(&p.delta)) {
    problem.SetParameterBlockConstant(&p.delta);
  }
}

// The joint-log analysis (curve --joint-log's): window, period, and phase 0 near --like's.
JointLogCurve analyse(const JointLog& log, const RobotChain& chain, const GaitFitOptions& o) {
  JointLogCurveOptions jo;
  jo.period_s = o.period_s;
  jo.phase_log = o.phase_log;
  if (o.like && o.like->robot.joints == log.joints) {
    jo.gait = o.like;
  }
  jo.bins = 36;
  return compute_joint_log_curve(log, chain, jo);
}

}  // namespace

GaitFit fit_gait(const JointLog& log, const RobotChain& chain, const GaitFitOptions& o) {
  if (o.like && o.like->robot.joints != log.joints) {
    throw InputError(log.source, "",
                     "expected " + std::to_string(o.like->robot.joints) +
                         " joint columns (the --like gait's robot.joints), got " +
                         std::to_string(log.joints));
  }
  const JointLogCurve c = analyse(log, chain, o);
  GaitFit fit;
  fit.first_row = c.first_row;
  fit.last_row = c.last_row;
  fit.window_begin_s = c.window_begin_s;
  fit.window_end_s = c.window_end_s;
  const Window d = window_of(log, chain, c.window_begin_s, c.window_end_s, c.window_begin_s);
  Gait shape = o.like ? *o.like : Gait{};
  shape.robot.joints = log.joints;
  if (!o.like) {
    shape.name = "fit";
    shape.lateral.temporal_multiplier =
        detect_multiplier(d, joints_of(shape, WaveKind::lateral), kTwoPi / c.period_s);
    shape.dorsal.temporal_multiplier =
        detect_multiplier(d, joints_of(shape, WaveKind::dorsal), kTwoPi / c.period_s);
  }
  bool moves[2] = {true, true};
  Parameters p = start_values(d, shape, c.period_s, c.t0_s - d.t_ref, o.like, log.source, moves);
  auto gait_of = [&](const Parameters& q) {
    Gait g = shape;
    g.lateral = get_wave(q.lateral, shape.lateral.temporal_multiplier);
    g.dorsal = get_wave(q.dorsal, shape.dorsal.temporal_multiplier);
    g.temporal_freq_rad_s = q.omega;
    g.dorsal_phase_shift_rad = wrap_angle(q.delta);
    return g;
  };
  fit.start_residual_rad = rms_residual(gait_of(p), d, p.t0);
  ceres::Problem problem;
  add_residuals(problem, d, shape, p);
  hold_undetermined(problem, shape, p, moves);
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
  so.max_num_iterations = 200;
  so.function_tolerance = 1e-12;
  so.parameter_tolerance = 1e-12;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  fit.iterations = static_cast<int>(summary.iterations.size());
  fit.gait = gait_of(p);
  fit.t0_s = d.t_ref + p.t0;
  fit.residual_rad = rms_residual(fit.gait, d, p.t0);
  for (int j = 0; j < log.joints; ++j) {
    JointFit jf;
    jf.index = j;
    const bool lateral = fit.gait.wave_of_joint(j) == WaveKind::lateral;
    jf.temporal_multiplier = (lateral ? fit.gait.lateral : fit.gait.dorsal).temporal_multiplier;
    const Sinusoid s = fit_sinusoid(d, j, jf.temporal_multiplier * p.omega, p.t0);
    jf.amplitude_rad = s.amplitude;
    jf.offset_rad = s.offset;
    jf.phase_rad = s.phase;
    jf.residual_rad = rms_residual(fit.gait, d, p.t0, j);
    fit.joints.push_back(jf);
  }
  return fit;
}

void compare_with_command(GaitFit& fit, const JointLog& command, const RobotChain& chain) {
  if (command.joints != static_cast<int>(fit.joints.size())) {
    throw InputError(command.source, "",
                     "expected " + std::to_string(fit.joints.size()) +
                         " joint columns (as the joint log), got " +
                         std::to_string(command.joints));
  }
  const double omega = fit.gait.temporal_freq_rad_s;
  const double cycle = kTwoPi / std::fabs(omega);
  const Window d =
      window_of(command, chain, fit.window_begin_s, fit.window_end_s, fit.window_begin_s);
  if (d.t.size() < 8 || d.t.front() > cycle ||
      d.t.back() < fit.window_end_s - fit.window_begin_s - cycle) {
    throw InputError(command.source, "",
                     "expected commands over the joint log's steady window (log time " +
                         std::to_string(fit.window_begin_s) + " to " +
                         std::to_string(fit.window_end_s) + " s, to within a cycle)");
  }
  const double t0 = fit.t0_s - d.t_ref;
  for (JointFit& j : fit.joints) {
    const double w = j.temporal_multiplier * omega;
    const Sinusoid s = fit_sinusoid(d, j.index, w, t0);
    j.commanded_amplitude_rad = s.amplitude;
    j.commanded_offset_rad = s.offset;
    if (s.amplitude > 1e-6) {
      j.amplitude_ratio = j.amplitude_rad / s.amplitude;
      j.lag_s = wrap_angle(s.phase - j.phase_rad) / w;
    }
  }
}

}  // namespace gaittrust
