#pragma once
// Timing tables (formats.md, gaittrust.timing/1): JSON, CSV, and a C++ header for robot
// controllers. Every number is written in its shortest round-trip form, so a table read back is
// equal to the one written.
#include <gaittrust/timing_table.hpp>
#include <string>
#include <string_view>

namespace gaittrust::io {

inline constexpr std::string_view kTimingFormat = "gaittrust.timing/1";

enum class TimingFileFormat { json, csv, cpp };

// "json", "csv", "cpp"; throws InputError naming `source` otherwise.
TimingFileFormat parse_timing_file_format(std::string_view name, const std::string& source);
// By extension: .csv, .hpp/.h, else json.
TimingFileFormat timing_file_format_for_path(std::string_view path);

std::string format_timing(const TimingTable& table, TimingFileFormat format);
void write_timing_file(const std::string& path, const TimingTable& table, TimingFileFormat format);

// Reads JSON or CSV (by content: '{' starts JSON, the "# gaittrust.timing/1" line CSV). Strict:
// unknown keys other than "x-" ones, bad numbers and broken knots are InputError naming the
// source and the line or key.
TimingTable parse_timing(std::string_view text, const std::string& source);
TimingTable read_timing_file(const std::string& path);

}  // namespace gaittrust::io
