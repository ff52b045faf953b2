#pragma once
// Trust tables (formats.md): JSON, CSV, YAML, and a C++ header for robot controllers.
#include <gaittrust/trust.hpp>
#include <string>
#include <string_view>

namespace gaittrust::io {

inline constexpr std::string_view kTrustFormat = "gaittrust.trust/1";

enum class TrustFileFormat { json, csv, yaml, cpp };

// "json", "csv", "yaml", "cpp"; throws InputError naming `source` otherwise.
TrustFileFormat parse_trust_file_format(std::string_view name, const std::string& source);
// By extension: .csv, .yaml/.yml, .hpp/.h, else json.
TrustFileFormat trust_file_format_for_path(std::string_view path);

std::string format_trust(const TrustTable& table, TrustFileFormat format);
void write_trust_file(const std::string& path, const TrustTable& table, TrustFileFormat format);

// Reads JSON, CSV or YAML (by content: '{' starts JSON, '#' or "begin"/"phase" CSV, else YAML).
TrustTable parse_trust(std::string_view text, const std::string& source);
TrustTable read_trust_file(const std::string& path);

}  // namespace gaittrust::io
