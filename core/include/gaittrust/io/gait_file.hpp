#pragma once
// Gait files (*.gait.json, formats.md): format "gaittrust.gait/1".
#include <gaittrust/model/gait.hpp>
#include <string>
#include <string_view>

namespace gaittrust::io {

inline constexpr std::string_view kGaitFormat = "gaittrust.gait/1";

// Parses and validates; throws InputError naming `source`, the line (syntax) or key path.
Gait parse_gait(std::string_view text, const std::string& source);
Gait read_gait_file(const std::string& path);
std::string format_gait(const Gait& gait);
void write_gait_file(const std::string& path, const Gait& gait);

}  // namespace gaittrust::io
