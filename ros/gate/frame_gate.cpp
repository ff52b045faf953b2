#include "frame_gate.hpp"

#include <functional>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/slam/gating.hpp>
#include <gaittrust/trust/trust.hpp>
#include <optional>

namespace gaittrust::ros_gate {

struct FrameGate::State {
  TrustTable table;
  std::optional<double> omega_rad_s;
  std::function<std::optional<double>(double)> phase_of;
};

FrameGate::FrameGate(const std::string& trust_file, const std::string& gait_file, double t0_s)
    : state_(std::make_unique<State>()) {
  state_->table = io::read_trust_file(trust_file);
  if (!gait_file.empty()) {
    state_->omega_rad_s = io::read_gait_file(gait_file).temporal_freq_rad_s;
    state_->phase_of = gait_phase_source(*state_->omega_rad_s, t0_s);
  }
}

FrameGate::~FrameGate() = default;

bool FrameGate::phase_from_gait() const {
  return state_->omega_rad_s.has_value();
}

double FrameGate::phase_at_stamp(double stamp_s) const {
  return state_->phase_of(stamp_s).value_or(0.0);  // the gait's phase is known at every time
}

double FrameGate::gait_rate_rad_s() const {
  return state_->omega_rad_s.value_or(0.0);
}

double FrameGate::trust(double phase) const {
  return state_->table.evaluate(phase);
}

}  // namespace gaittrust::ros_gate
