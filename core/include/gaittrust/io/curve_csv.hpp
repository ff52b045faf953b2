#pragma once
// The curve CSV of `gaittrust curve`: header phase,deviation_deg,angular_speed_deg_s.
#include <gaittrust/curve.hpp>
#include <string>

namespace gaittrust::io {

std::string format_curve_csv(const DeviationCurve& curve);
// The header and the rows of format_curve_csv(curve) whose phase lies in [phase_min, phase_max]
// (the workbench plot's visible range), each row byte for byte as in the whole file.
std::string format_curve_csv_range(const DeviationCurve& curve, double phase_min, double phase_max);

}  // namespace gaittrust::io
