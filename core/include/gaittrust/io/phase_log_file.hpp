#pragma once
// Phase log files (formats.md): a `timestamp_s,phase` header, then rows; errors name file and line.
#include <gaittrust/slam/phase_log.hpp>
#include <string>
#include <string_view>

namespace gaittrust::io {

PhaseLog parse_phase_log(std::string_view text, const std::string& source);
PhaseLog read_phase_log(const std::string& path);

}  // namespace gaittrust::io
