// The trust file's public entry points: each format's writer (picked by table_writers.hpp's
// dispatcher) and reader (trust_document.hpp holds the model they share; one file per format).
#include <gaittrust/error.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/text/atomic_file.hpp>

#include "text/json_reader.hpp"
#include "io/table_writers.hpp"
#include "trust_document.hpp"

namespace gaittrust::io {

namespace {

const detail::TableWriters<TrustTable> kTrustWriters{
    [](const TrustTable& t) { return detail::table_to_json(t).dump(2) + "\n"; },
    detail::format_trust_csv,
    detail::format_trust_yaml,
    detail::format_trust_cpp,
    detail::format_trust_ros2,
};

}  // namespace

std::string format_trust(const TrustTable& table, TrustFileFormat format,
                         std::string_view ros2_node) {
  return detail::format_table(table, format, ros2_node, kTrustWriters);
}

void write_trust_file(const std::string& path, const TrustTable& table, TrustFileFormat format,
                      std::string_view ros2_node) {
  write_file_atomically(path, format_trust(table, format, ros2_node));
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
