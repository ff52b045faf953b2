#pragma once
// The curve CSV of `gaittrust curve`: header phase,deviation_deg,angular_speed_deg_s; with
// `curve --flag-spikes`, a fourth column speed_spike (1 where flag_speed_spikes() flags the
// sample's speed as an artefact of the chassis, else 0; formats.md).
#include <gaittrust/model/curve.hpp>
#include <string>
#include <vector>

namespace gaittrust::io {

std::string format_curve_csv(const DeviationCurve& curve);
// spikes: one flag per sample (flag_speed_spikes(curve)).
std::string format_curve_csv(const DeviationCurve& curve, const std::vector<char>& spikes);
// The header and the rows of format_curve_csv(curve) whose phase lies in [phase_min, phase_max]
// (the workbench plot's visible range), each row byte for byte as in the whole file.
std::string format_curve_csv_range(const DeviationCurve& curve, double phase_min, double phase_max);

}  // namespace gaittrust::io
