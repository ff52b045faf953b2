#include "gui/timing_model.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/render/deviation_plot.hpp>
#include <gaittrust/text/number_format.hpp>
#include <gaittrust/timing/joint_speed_need.hpp>
#include <gaittrust/timing/servo_feasible_timing.hpp>
#include <gaittrust/timing/timing.hpp>
#include <gaittrust/timing/timing_design.hpp>
#include <limits>
#include <numbers>

namespace gaittrust::gui {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// The head's rotation per cycle over sample step i (deg/cycle) at `phase`.
double speed_deg_cycle(const DeviationCurve& curve, double phase) {
  const int i = std::clamp(static_cast<int>(phase * curve.samples), 0, curve.samples - 1);
  return curve.angular_speed_rad_cycle[i] * kDegPerRad;
}

}  // namespace

void TimingModel::update(long long revision, const std::string& gait_name,
                         const DeviationCurve& curve, const TrustTable& trust,
                         const TimingSettings& settings) {
  if (revision == revision_) {
    return;
  }
  compute(gait_name, curve, trust, settings);
  revision_ = revision;
}

void TimingModel::compute(const std::string& gait_name, const DeviationCurve& curve,
                          const TrustTable& trust, const TimingSettings& settings) {
  const auto t0 = std::chrono::steady_clock::now();
  table_.reset();
  message_.clear();
  summary_ = {};
  series_ = {};
  if (curve.samples < 1 || curve.angular_speed_rad_cycle.size() != std::size_t(curve.samples)) {
    message_ = "no curve";
  } else if (settings.mode == TimingMode::designed) {
    design(gait_name, curve, trust, settings);
  } else {
    dwell(gait_name, curve, trust, settings);
  }
  if (table_) {
    TimingSummary& s = summary_;
    const double fps = settings.camera_rate_hz;
    s.uniform_cycle_time_s = 1.0 / s.base_cycles_per_s;
    s.trusted_frames_per_cycle = s.trusted_time_s * fps;
    s.uniform_trusted_frames_per_cycle = trust.trusted_fraction() * s.uniform_cycle_time_s * fps;
    sample(curve, trust);
  }
  compute_ms_ =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Exactly what `gaittrust timing` computes for the same curve, table, limit and rate.
void TimingModel::design(const std::string& gait_name, const DeviationCurve& curve,
                         const TrustTable& trust, const TimingSettings& s) {
  const double limit = s.limit_deg_s();
  std::optional<TimingDesigner> designer;
  try {
    designer.emplace(curve, trust, limit);
  } catch (const InputError& e) {
    message_ = "no timing: " + e.expected();
    return;
  }
  if (servo_design(gait_name, curve, trust, s, *designer)) {
    return;
  }
  double base = s.cycles_per_s;
  if (s.rate == TimingRateKind::average) {
    const auto solved = designer->base_rate_for_cycle_time(1.0 / s.average_cycles_per_s);
    if (!solved) {
      const double least_s = designer->min_cycle_time_s();
      message_ = "no timing: at " + io::format_number(limit) +
                 " deg/s the trusted phases alone take " + io::format_number(least_s) +
                 " s; choose an average rate below " + io::format_number(1.0 / least_s) +
                 " cycles/s";
      return;
    }
    base = *solved;
  }
  table_ = designer->design(base, gait_name, trust.sensor);
  TimingSummary& m = summary_;
  m.base_cycles_per_s = base;
  m.limit_deg_s = limit;
  m.trusted_time_s = designer->trusted_time_s(base);
  m.worst_blur_px =
      blur_px(designer->peak_trusted_speed_deg_s(base, true), s.exposure_s, s.focal_px);
  m.uniform_worst_blur_px =
      blur_px(designer->peak_trusted_speed_deg_s(base, false), s.exposure_s, s.focal_px);
  m.identity = designer->is_identity(base);
  if (m.identity) {
    message_ = "the gait already meets the limit at this rate: the warp is the identity";
  }
}

// With the robot's joint speed limit: the servo-feasible warp, as `gaittrust timing` designs it by
// default (no phase acceleration bound). False when the robot has no limit.
bool TimingModel::servo_design(const std::string& gait_name, const DeviationCurve& curve,
                               const TrustTable& trust, const TimingSettings& s,
                               const TimingDesigner& head) {
  const double w = robot_joint_speed_limit_rad_s(curve);
  if (!std::isfinite(w) || !curve.gait) {
    return false;
  }
  const ServoFeasibleDesigner servo(*curve.gait, {w, std::numeric_limits<double>::infinity()},
                                    &head);
  TimingSummary& m = summary_;
  m.joint_limit_rad_s = w;
  m.highest_average_cycles_per_s = servo.highest_average_rate();
  if (s.rate == TimingRateKind::average) {
    auto t = servo.design_average(s.average_cycles_per_s, gait_name, trust.sensor);
    if (!t) {
      message_ = "no timing: with the joints at most " + io::format_number(w) +
                 " rad/s and the head limit where trusted, the highest average rate is " +
                 io::format_number(m.highest_average_cycles_per_s) + " cycles/s";
      return true;
    }
    table_ = std::move(*t);
  } else {
    table_ = servo.design_base(s.cycles_per_s, gait_name, trust.sensor);
  }
  const double base = table_->base_cycles_per_s;
  m.base_cycles_per_s = base;
  m.limit_deg_s = head.max_speed_deg_s();
  m.trusted_time_s = table_->trusted_time_share * table_->cycle_time_s;
  // Every cell runs at most the head designer's rate at this base: its warped peak bounds ours.
  m.worst_blur_px = blur_px(head.peak_trusted_speed_deg_s(base, true), s.exposure_s, s.focal_px);
  m.uniform_worst_blur_px =
      blur_px(head.peak_trusted_speed_deg_s(base, false), s.exposure_s, s.focal_px);
  return true;
}

// The constant dwell factor as a timing table at the base rate: DwellWarp's knots, in seconds.
void TimingModel::dwell(const std::string& gait_name, const DeviationCurve& curve,
                        const TrustTable& trust, const TimingSettings& s) {
  const DwellWarp warp(trust, s.dwell_factor);
  const double base =
      s.rate == TimingRateKind::average ? s.average_cycles_per_s * warp.cycle() : s.cycles_per_s;
  TimingTable t;
  t.gait = gait_name;
  t.sensor = trust.sensor;
  t.base_cycles_per_s = base;
  t.knot_phase = warp.knot_phase();
  t.knot_time_s.clear();
  for (double k : warp.knot_time()) {
    t.knot_time_s.push_back(k / base);
  }
  t.cycle_time_s = t.knot_time_s.back();
  t.trusted_time_share = std::clamp(warp.trusted_time() / warp.cycle(), 0.0, 1.0);
  // The head speed the dwell keeps where trusted: its worst trusted sample.
  double warped = 0.0, uniform = 0.0;
  for (int i = 0; i < curve.samples; ++i) {
    if (trust.evaluate(curve.phase(i)) > 0.0) {
      const double w = curve.angular_speed_rad_cycle[i] * kDegPerRad;
      warped = std::max(warped, w * t.rate_cycles_per_s(curve.phase(i)));
      uniform = std::max(uniform, w * base);
    }
  }
  if (!(warped > 0.0)) {
    message_ = "no timing: no trusted sample where the head turns (a dwell slows nothing)";
    return;
  }
  t.max_speed_deg_s = warped;
  summary_.base_cycles_per_s = base;
  summary_.limit_deg_s = warped;
  summary_.trusted_time_s = warp.trusted_time() / base;
  summary_.worst_blur_px = blur_px(warped, s.exposure_s, s.focal_px);
  summary_.uniform_worst_blur_px = blur_px(uniform, s.exposure_s, s.focal_px);
  table_ = std::move(t);
}

void TimingModel::sample(const DeviationCurve& curve, const TrustTable& trust) {
  const TimingTable& t = *table_;
  const int n = kPlotSamples;
  series_.phase.resize(n);
  series_.speed_deg_s.resize(n);
  series_.unwarped_deg_s.resize(n);
  for (int k = 0; k < n; ++k) {
    const double p = t.phase_at(t.cycle_time_s * k / n);
    const double w = speed_deg_cycle(curve, p);
    series_.phase[k] = p;
    series_.speed_deg_s[k] = w * t.rate_cycles_per_s(p);
    series_.unwarped_deg_s[k] = w * t.base_cycles_per_s;
  }
  for (const auto& [a, b] : render::trusted_ranges(trust)) {
    series_.trusted_s.emplace_back(t.time_at(a), b >= 1.0 ? t.cycle_time_s : t.time_at(b));
  }
  if (summary_.joint_limit_rad_s > 0.0 && curve.gait) {
    sample_joints(*curve.gait);
  }
}

void TimingModel::sample_joints(const Gait& gait) {
  const TimingTable& t = *table_;
  const int n = kPlotSamples;
  const double w = summary_.joint_limit_rad_s;
  series_.joint_speed_rad_s.resize(n);
  series_.unwarped_joint_rad_s.resize(n);
  const double dt = t.cycle_time_s / n;
  for (int k = 0; k < n; ++k) {
    const double p = series_.phase[k];
    double need = 0.0;
    for (int j = 0; j < gait.robot.joints; ++j) {
      need = std::max(need, std::fabs(joint_rate_rad_cycle(gait, j, p)));
    }
    series_.joint_speed_rad_s[k] = need * t.rate_cycles_per_s(p);
    series_.unwarped_joint_rad_s[k] = need * t.base_cycles_per_s;
    if (series_.joint_speed_rad_s[k] >= 0.999 * w) {
      auto& hits = series_.at_joint_limit_s;
      if (!hits.empty() && hits.back().second >= k * dt - 0.5 * dt) {
        hits.back().second = (k + 1) * dt;
      } else {
        hits.emplace_back(k * dt, (k + 1) * dt);
      }
    }
  }
}

double advance_on_timing(const TimingTable& table, double phase, double dt_s) {
  return table.phase_at(table.time_at(phase) + dt_s);
}

}  // namespace gaittrust::gui
