#pragma once
// A simulation folder's report.json (format "gaittrust.simulation/2", experiment.md), read
// strictly: a missing or unknown key, or a value of the wrong type, is an InputError naming the
// file and the key path. The run's "ate" and "rpe" objects are those of io/metrics_json.hpp.
// Format 1 (odometry chains, no edge kinds and no optimised run) is still read, and written back
// as format 1.
#include <gaittrust/sim/simulation_folder.hpp>
#include <string>
#include <string_view>

namespace gaittrust::io {

inline constexpr std::string_view kSimulationReportFormat = "gaittrust.simulation/2";
inline constexpr std::string_view kSimulationReportFormat1 = "gaittrust.simulation/1";

std::string format_simulation_report(const SimulationReport& report);  // ends with a newline
SimulationReport parse_simulation_report(std::string_view text, const std::string& source);
SimulationReport read_simulation_report(const std::string& path);

}  // namespace gaittrust::io
