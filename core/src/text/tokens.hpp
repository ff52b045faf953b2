#pragma once
// Field splitting and whole-token number parsing (internal), shared by the text readers so every
// reader accepts the same numbers: what std::from_chars reads, the whole token, no leading '+' and
// no surrounding white space.
#include <string_view>
#include <vector>

namespace gaittrust::io::detail {

// What separates the fields of a line. White space is ' ', '\t' and '\r' (so a CRLF line end is
// not part of the last field).
enum class Separators { white_space, white_space_and_commas };

// The non-empty fields of a line, in order; runs of separators count as one.
std::vector<std::string_view> split_fields(
    std::string_view line, Separators separators = Separators::white_space_and_commas);
// The same into `out` (cleared first), for readers that reuse one vector per line.
void split_fields(std::string_view line, std::vector<std::string_view>& out,
                  Separators separators = Separators::white_space_and_commas);

// The comma-separated cells of a CSV line, each trimmed, an empty cell kept as empty (a reader
// names it as an error), into `out` (cleared first).
void split_cells(std::string_view line, std::vector<std::string_view>& out);

// `s` without leading and trailing white space (' ', '\t', '\r').
std::string_view trim(std::string_view s);

// A double spelling the whole token; inf and nan are accepted (a caller may want to tell them
// from words). False on anything else, including out-of-range values.
bool parse_number(std::string_view s, double& out);
// A finite double spelling the whole token.
bool parse_finite(std::string_view s, double& out);
// Time stamps are seconds within +-kMaxAbsTimestamp_s (about 31 700 years either side of zero,
// which holds Unix time and any clock since boot): differences of two stamps and the phase
// interpolated between them stay finite and precise to about 0.1 ms. docs/cli.md states it.
inline constexpr double kMaxAbsTimestamp_s = 1e12;
// A time stamp spelling the whole token, finite and within +-kMaxAbsTimestamp_s.
bool parse_timestamp_s(std::string_view s, double& out);
// A whole number spelling the whole token (an optional '-', digits), within long long.
bool parse_integer(std::string_view s, long long& out);

}  // namespace gaittrust::io::detail
