#pragma once
// A CSV file's metadata comment line (internal): "# FORMAT key=value key=value ...", each value a
// bare word or JSON text (a number, a quoted string, ...).
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace gaittrust::io::detail {

// " key=value" for the comment line: a string bare when it has no space, quote, '=', '#' or
// backslash and does not read as JSON (so "1" stays a string), anything else as JSON text.
std::string key_value_item(const std::string& key, const nlohmann::json& value);

// The pairs after `prefix` (which the line must start with), in order. A value reads as JSON when
// it is JSON, else as a bare string. Throws InputError(source, where, ...) on a missing '=', an
// unclosed quote, non-UTF-8 text or a repeated key.
std::vector<std::pair<std::string, nlohmann::json>> parse_key_value_line(const std::string& line,
                                                                         const std::string& prefix,
                                                                         const std::string& source,
                                                                         const std::string& where);

}  // namespace gaittrust::io::detail
