// The timing designer's rows of the parameter registry (model/parameter_registry.hpp).
#include <gaittrust/model/parameter_registry.hpp>
#include <gaittrust/timing/timing_settings.hpp>
#include <type_traits>

#include "model/parameter_rows.hpp"

namespace gaittrust {

namespace {

using detail::exclusive_min;
constexpr auto timing_def = &detail::make_def<TimingSettings>;

template <auto Member>
double timing_field(const TimingSettings& t) {
  return static_cast<double>(t.*Member);
}
template <auto Member>
void set_timing_field(TimingSettings& t, double v) {
  using T = std::remove_reference_t<decltype(t.*Member)>;
  if constexpr (std::is_enum_v<T>) {
    t.*Member = static_cast<T>(static_cast<int>(v));
  } else {
    t.*Member = static_cast<T>(v);
  }
}

// The ranges `gaittrust timing` accepts (every value > 0), bounded so a slider or a typed value
// cannot make the designer's arithmetic overflow.
std::vector<ParameterDef> build_timing_parameters() {
  using S = TimingSettings;
  return {
      timing_def("timing.mode", "timing", "", "Timing: 0 constant dwell factor, 1 designed warp",
                 true, 0, 1, 0, 1, "%.0f", timing_field<&S::mode>, set_timing_field<&S::mode>),
      timing_def("timing.dwell_factor", "dwell factor", "",
                 "Dwell timing: the phase advances this many times slower where trusted", false,
                 1.0, 1000.0, 1.0, 10.0, "%.2fx", timing_field<&S::dwell_factor>,
                 set_timing_field<&S::dwell_factor>),
      exclusive_min(timing_def("timing.camera_rate_hz", "camera rate (fps)", "Hz",
                               "Camera frame rate: trusted frames per cycle", false, 0.0, 1e4, 1.0,
                               120.0, "%.0f", timing_field<&S::camera_rate_hz>,
                               set_timing_field<&S::camera_rate_hz>)),
      timing_def("timing.limit", "limit", "",
                 "Designed timing: the limit as 0 a blur in px, 1 a head speed in deg/s", true, 0,
                 1, 0, 1, "%.0f", timing_field<&S::limit>, set_timing_field<&S::limit>),
      exclusive_min(timing_def("timing.blur_px", "blur limit (px)", "px",
                               "Designed timing: at most this blur where trusted, B / (FX * E)",
                               false, 0.0, 1e4, 0.1, 20.0, "%.2f", timing_field<&S::blur_px>,
                               set_timing_field<&S::blur_px>)),
      exclusive_min(timing_def("timing.max_speed_deg_s", "speed limit (deg/s)", "deg/s",
                               "Designed timing: the head turns at most this fast where trusted",
                               false, 0.0, 1e7, 1.0, 2000.0, "%.1f",
                               timing_field<&S::max_speed_deg_s>,
                               set_timing_field<&S::max_speed_deg_s>)),
      exclusive_min(timing_def("timing.exposure_s", "exposure (s)", "s",
                               "Camera exposure time E (the simulated Kinect: 1/60 s)", false, 0.0,
                               10.0, 0.001, 0.05, "%.4f", timing_field<&S::exposure_s>,
                               set_timing_field<&S::exposure_s>)),
      exclusive_min(timing_def("timing.focal_px", "focal length (px)", "px",
                               "Camera focal length FX (the simulated Kinect: 609 px)", false, 0.0,
                               1e5, 100.0, 2000.0, "%.0f", timing_field<&S::focal_px>,
                               set_timing_field<&S::focal_px>)),
      timing_def("timing.rate", "rate", "",
                 "Rate: 0 the base rate outside the slowed phases, 1 the average over a cycle",
                 true, 0, 1, 0, 1, "%.0f", timing_field<&S::rate>, set_timing_field<&S::rate>),
      exclusive_min(timing_def("timing.cycles_per_s", "base rate (cycles/s)", "cycles/s",
                               "Phase rate outside the slowed phases", false, 0.0, 1e3, 0.05, 5.0,
                               "%.3f", timing_field<&S::cycles_per_s>,
                               set_timing_field<&S::cycles_per_s>)),
      exclusive_min(timing_def("timing.average_cycles_per_s", "average rate (cycles/s)", "cycles/s",
                               "Average rate: one warped cycle lasts 1/A s", false, 0.0, 1e3, 0.05,
                               5.0, "%.3f", timing_field<&S::average_cycles_per_s>,
                               set_timing_field<&S::average_cycles_per_s>)),
  };
}

}  // namespace

const std::vector<ParameterDef>& timing_parameters() {
  static const std::vector<ParameterDef> table = build_timing_parameters();
  return table;
}

}  // namespace gaittrust
