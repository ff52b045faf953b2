#include <algorithm>
#include <cmath>
#include <gaittrust/model/curve.hpp>

#include "curve_kernel.hpp"

namespace gaittrust {

struct CurveWorkspace::Buffers {
  detail::KernelInput input;
  detail::KernelBuffers kernel;
};

CurveWorkspace::CurveWorkspace() : buffers_(std::make_unique<Buffers>()) {}
CurveWorkspace::~CurveWorkspace() = default;
CurveWorkspace::CurveWorkspace(CurveWorkspace&&) noexcept = default;
CurveWorkspace& CurveWorkspace::operator=(CurveWorkspace&&) noexcept = default;

double DeviationCurve::angular_speed_deg_s(int i) const {
  // rad per cycle times cycles per second, in degrees.
  return angular_speed_rad_cycle[i] * std::fabs(temporal_freq_rad_s) / (2.0 * std::numbers::pi) *
         180.0 / std::numbers::pi;
}

double DeviationCurve::max_deviation_deg() const {
  return deviation_deg.empty() ? 0.0
                               : *std::max_element(deviation_deg.begin(), deviation_deg.end());
}

double DeviationCurve::min_deviation_deg() const {
  return deviation_deg.empty() ? 0.0
                               : *std::min_element(deviation_deg.begin(), deviation_deg.end());
}

std::vector<CurveMinimum> local_minima(const DeviationCurve& curve) {
  std::vector<CurveMinimum> minima;
  const int s = curve.samples;
  const auto& d = curve.deviation_deg;
  if (s < 3) {
    return minima;
  }
  for (int i = 0; i < s; ++i) {
    const double prev = d[(i + s - 1) % s], here = d[i], next = d[(i + 1) % s];
    // A strict drop into the sample; the plateau's first sample; then no lower sample next.
    if (!(here < prev && here <= next)) {
      continue;
    }
    CurveMinimum m;
    m.sample = i;
    const double denom = prev - 2.0 * here + next;
    double delta = denom > 0.0 ? 0.5 * (prev - next) / denom : 0.0;
    delta = std::clamp(delta, -0.5, 0.5);
    m.deviation_deg = here - 0.25 * (prev - next) * delta;
    m.phase = wrap_phase((i + delta) / s);
    minima.push_back(m);
  }
  return minima;
}

namespace detail {

void fill_kernel_input(const Gait& gait, int samples, KernelInput& in) {
  const int n = gait.robot.joints;
  in.samples = samples;
  in.half_length_m = 0.5 * gait.robot.module_length_m;
  in.temporal_multiplier[0] = gait.lateral.temporal_multiplier;
  in.temporal_multiplier[1] = gait.dorsal.temporal_multiplier;
  in.joints.resize(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    const WaveKind kind = gait.wave_of_joint(j);
    const Wave& w = kind == WaveKind::lateral ? gait.lateral : gait.dorsal;
    auto& jt = in.joints[static_cast<std::size_t>(j)];
    jt.axis = j % 2;
    jt.wave = kind == WaveKind::lateral ? 0 : 1;
    jt.offset_rad = w.offset_rad;
    jt.amplitude_rad = w.amplitude_rad + w.amplitude_slope_rad * (j / 2);
    jt.spatial_rad = w.spatial_freq_rad * (j + 1) +
                     (kind == WaveKind::dorsal ? gait.dorsal_phase_shift_rad : 0.0);
  }
  const Eigen::Vector3d dir = gait.robot.camera_mount.rotation().col(2);
  for (int k = 0; k < 3; ++k) {
    in.camera_dir[k] = dir(k);
  }
}

}  // namespace detail

void compute_curve(const Gait& gait, int samples, CurveWorkspace& workspace, DeviationCurve& out,
                   CurveParts parts) {
  auto& in = workspace.buffers().input;
  detail::fill_kernel_input(gait, samples, in);
  out.samples = samples;
  out.temporal_freq_rad_s = gait.temporal_freq_rad_s;
  out.robot.reset();
  out.deviation_deg.resize(static_cast<std::size_t>(samples));
  const bool speed = parts == CurveParts::deviation_and_speed;
  out.angular_speed_rad_cycle.resize(speed ? static_cast<std::size_t>(samples) : 0);
  if (!speed) {
    out.gait.reset();  // the sweep's hot path: no copy of the gait
  } else if (!out.gait || !(*out.gait == gait)) {
    out.gait = std::make_shared<const Gait>(gait);
  }
  detail::run_curve_kernel(in, workspace.buffers().kernel, out.deviation_deg.data(),
                           speed ? out.angular_speed_rad_cycle.data() : nullptr);
}

DeviationCurve compute_curve(const Gait& gait, int samples) {
  CurveWorkspace ws;
  DeviationCurve curve;
  compute_curve(gait, samples, ws, curve);
  return curve;
}

}  // namespace gaittrust
