#include <cmath>
#include <gaittrust/io/gait_fit_report.hpp>
#include <nlohmann/json.hpp>
#include <numbers>

namespace gaittrust::io {

std::string format_gait_fit_report(const GaitFit& fit, const std::string& joint_log,
                                   const std::string& against) {
  using J = nlohmann::ordered_json;
  J doc;
  doc["format"] = "gaittrust.gait_fit/1";
  doc["joint_log"] = joint_log;
  if (!against.empty()) {
    doc["against"] = against;
  }
  doc["window_s"] = J::array({fit.window_begin_s, fit.window_end_s});
  doc["t0_s"] = fit.t0_s;
  doc["temporal_freq_rad_s"] = fit.gait.temporal_freq_rad_s;
  doc["period_s"] = 2.0 * std::numbers::pi / std::fabs(fit.gait.temporal_freq_rad_s);
  doc["residual_rad"] = fit.residual_rad;
  doc["start_residual_rad"] = fit.start_residual_rad;
  doc["iterations"] = fit.iterations;
  J joints = J::array();
  for (const JointFit& j : fit.joints) {
    J o;
    o["index"] = j.index;
    o["temporal_multiplier"] = j.temporal_multiplier;
    o["amplitude_rad"] = j.amplitude_rad;
    o["offset_rad"] = j.offset_rad;
    o["phase_rad"] = j.phase_rad;
    o["residual_rad"] = j.residual_rad;
    if (!against.empty()) {
      o["commanded_amplitude_rad"] = j.commanded_amplitude_rad.value_or(0.0);
      o["commanded_offset_rad"] = j.commanded_offset_rad.value_or(0.0);
      // A command that does not move has no ratio or lag.
      o["amplitude_ratio"] = j.amplitude_ratio ? J(*j.amplitude_ratio) : J(nullptr);
      o["lag_s"] = j.lag_s ? J(*j.lag_s) : J(nullptr);
    }
    joints.push_back(o);
  }
  doc["joints"] = joints;
  return doc.dump(2) + "\n";
}

}  // namespace gaittrust::io
