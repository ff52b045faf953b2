#pragma once
// The curve CSV of `gaittrust curve`: header phase,deviation_deg,angular_speed_deg_s.
#include <gaittrust/curve.hpp>
#include <string>

namespace gaittrust::io {

std::string format_curve_csv(const DeviationCurve& curve);

}  // namespace gaittrust::io
