#include <gaittrust/model/parameter_registry.hpp>
#include <gaittrust/timing/timing_settings.hpp>

namespace gaittrust {

double TimingSettings::limit_deg_s() const {
  return limit == TimingLimitKind::blur_px ? blur_limit_deg_s(blur_px, exposure_s, focal_px)
                                           : max_speed_deg_s;
}

void validate(const TimingSettings& settings, const std::string& source) {
  for (const ParameterDef& p : timing_parameters()) {
    check_parameter_value(p, p.get(settings), source);
  }
}

std::string_view timing_mode_name(TimingMode mode) {
  return mode == TimingMode::dwell ? "dwell" : "designed";
}

std::string_view timing_limit_name(TimingLimitKind kind) {
  return kind == TimingLimitKind::blur_px ? "blur_px" : "speed_deg_s";
}

std::string_view timing_rate_name(TimingRateKind kind) {
  return kind == TimingRateKind::base ? "base" : "average";
}

}  // namespace gaittrust
