// The trust file's public entry points: the format by name or extension, and each format's writer
// and reader (trust_document.hpp holds the model they share; one file per format).
#include <gaittrust/error.hpp>
#include <gaittrust/io/atomic_file.hpp>
#include <gaittrust/io/trust_file.hpp>

#include "json_reader.hpp"
#include "trust_document.hpp"

namespace gaittrust::io {

TrustFileFormat parse_trust_file_format(std::string_view name, const std::string& source) {
  if (name == "json") {
    return TrustFileFormat::json;
  }
  if (name == "csv") {
    return TrustFileFormat::csv;
  }
  if (name == "yaml") {
    return TrustFileFormat::yaml;
  }
  if (name == "cpp") {
    return TrustFileFormat::cpp;
  }
  throw InputError(source, "", "expected json, csv, yaml or cpp, got '" + std::string(name) + "'");
}

TrustFileFormat trust_file_format_for_path(std::string_view path) {
  auto ends = [&](std::string_view ext) {
    return path.size() >= ext.size() && path.substr(path.size() - ext.size()) == ext;
  };
  if (ends(".csv")) {
    return TrustFileFormat::csv;
  }
  if (ends(".yaml") || ends(".yml")) {
    return TrustFileFormat::yaml;
  }
  if (ends(".hpp") || ends(".h")) {
    return TrustFileFormat::cpp;
  }
  return TrustFileFormat::json;
}

std::string format_trust(const TrustTable& table, TrustFileFormat format) {
  switch (format) {
    case TrustFileFormat::json:
      return detail::table_to_json(table).dump(2) + "\n";
    case TrustFileFormat::csv:
      return detail::format_trust_csv(table);
    case TrustFileFormat::yaml:
      return detail::format_trust_yaml(table);
    case TrustFileFormat::cpp:
      return detail::format_trust_cpp(table);
  }
  return {};
}

void write_trust_file(const std::string& path, const TrustTable& table, TrustFileFormat format) {
  write_file_atomically(path, format_trust(table, format));
}

TrustTable parse_trust(std::string_view text, const std::string& source) {
  text = checked_text(text, source);  // a byte-order mark would pass for YAML
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) {
    throw InputError(source, "line 1",
                     "expected a trust table (JSON, CSV or YAML), got an empty file");
  }
  if (text[first] == '{') {
    return detail::table_from_json(detail::parse_json(text, source), source);
  }
  if (text.substr(first).rfind("# " + std::string(kTrustFormat), 0) == 0) {
    return detail::parse_trust_csv(text, source);
  }
  return detail::parse_trust_yaml(text, source);
}

TrustTable read_trust_file(const std::string& path) {
  return parse_trust(read_text_file(path), path);
}

}  // namespace gaittrust::io
