// The CSV trust table: a comment line with the document's keys, then the rows.
#include <algorithm>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/text/number_format.hpp>
#include <set>
#include <sstream>

#include "text/key_value_line.hpp"
#include "text/tokens.hpp"
#include "trust_document.hpp"
#include "trust_rule_codec.hpp"

namespace gaittrust::io::detail {

using J = nlohmann::ordered_json;

namespace {

double csv_number(const std::string& cell, const std::string& source, const std::string& where) {
  double v = 0.0;
  if (!parse_finite(trim(cell), v)) {
    throw InputError(source, where, "expected a finite number, got '" + cell + "'");
  }
  return v;
}

}  // namespace

std::string format_trust_csv(const TrustTable& t) {
  const J doc = table_to_json(t);
  std::string out = "# " + std::string(kTrustFormat);
  for (const char* key : {"gait", "sensor", "kind", "default"}) {
    if (doc.contains(key)) {
      out += key_value_item(key, doc[key]);
    }
  }
  if (doc.contains("rule")) {
    for (const auto& [k, v] : doc["rule"].items()) {
      out += key_value_item(k, v);
    }
  }
  for (const auto& [k, v] : t.user_keys) {
    out += key_value_item(k, J::parse(v));
  }
  out += "\n";
  if (t.kind == TrustKind::step) {
    out += "begin,end,trust\n";
    for (const auto& iv : t.intervals) {
      out += format_number(iv.begin) + "," + format_number(iv.end) + "," + format_number(iv.trust) +
             "\n";
    }
  } else {
    out += "phase,trust\n";
    const auto s = static_cast<double>(t.samples.size());
    for (std::size_t i = 0; i < t.samples.size(); ++i) {
      out += format_number(static_cast<double>(i) / s) + "," + format_number(t.samples[i]) + "\n";
    }
  }
  return out;
}

TrustTable parse_trust_csv(std::string_view text, const std::string& source) {
  std::vector<std::string> lines;
  {
    std::string line;
    std::istringstream in{std::string(text)};
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '\r') {
        line.pop_back();
      }
      lines.push_back(line);
    }
  }
  const std::string prefix = "# " + std::string(kTrustFormat);
  if (lines.empty() || lines[0].rfind(prefix, 0) != 0) {
    throw InputError(source, "line 1", "expected the comment line '" + prefix + " key=value ...'");
  }
  // The comment line's key=value pairs become the JSON document's keys.
  nlohmann::json doc;
  doc["format"] = kTrustFormat;
  nlohmann::json rule = nlohmann::json::object();
  const std::set<std::string>& rule_keys = trust_rule_keys();
  // Read as the timing and curve CSVs' comment lines are: a name that reads as JSON ("true",
  // "1e5", "[1]") was written quoted, so it comes back as the string it was.
  for (auto& [key, value] : parse_key_value_line(lines[0], prefix, source, "line 1")) {
    if (doc.contains(key) || rule.contains(key)) {
      throw InputError(source, "line 1", "expected each key once, got " + key + " twice");
    }
    (rule_keys.count(key) ? rule[key] : doc[key]) = std::move(value);
  }
  if (!rule.empty()) {
    doc["rule"] = rule;
  }
  const bool sampled = doc.contains("kind") && doc["kind"] == "sampled";
  const std::string header = sampled ? "phase,trust" : "begin,end,trust";
  if (lines.size() < 2 || lines[1] != header) {
    throw InputError(source, "line 2", "expected the header '" + header + "'");
  }
  nlohmann::json rows = nlohmann::json::array();
  const auto data_rows = static_cast<double>(std::count_if(
      lines.begin() + 2, lines.end(), [](const std::string& l) { return !l.empty(); }));
  for (std::size_t n = 2; n < lines.size(); ++n) {
    const std::string& line = lines[n];
    if (line.empty()) {
      continue;
    }
    const std::string where = "line " + std::to_string(n + 1);
    std::vector<std::string> cells;
    std::size_t start = 0;
    for (auto comma = line.find(',');; comma = line.find(',', start)) {
      cells.push_back(
          line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
      if (comma == std::string::npos) {
        break;
      }
      start = comma + 1;
    }
    const std::size_t want = sampled ? 2 : 3;
    if (cells.size() != want) {
      throw InputError(source, where,
                       "expected " + std::to_string(want) + " comma-separated numbers, got " +
                           std::to_string(cells.size()));
    }
    if (sampled) {
      // The phase column must be i / S: the file is a sampled table, not a free curve.
      const double phase = csv_number(cells[0], source, where);
      const double expected = static_cast<double>(rows.size()) / data_rows;
      if (std::fabs(phase - expected) > 1e-9) {
        throw InputError(source, where,
                         "expected phase " + format_number(expected) +
                             " (row index / row count), got " + cells[0]);
      }
      rows.push_back(csv_number(cells[1], source, where));
    } else {
      rows.push_back(nlohmann::json{{"begin", csv_number(cells[0], source, where)},
                                    {"end", csv_number(cells[1], source, where)},
                                    {"trust", csv_number(cells[2], source, where)}});
    }
  }
  doc[sampled ? "samples" : "intervals"] = rows;
  try {
    return table_from_json(doc, source);
  } catch (const InputError& e) {
    // Point at the CSV line where the JSON key path names a row.
    std::string where = e.where();
    const auto lb = where.find('['), rb = where.find(']');
    if (lb != std::string::npos && rb != std::string::npos) {
      const auto row = std::stoul(where.substr(lb + 1, rb - lb - 1));
      where = "line " + std::to_string(row + 3) + ", " + where;
    } else if (where.find("key ") == 0) {
      where = "line 1, " + where;
    }
    throw InputError(source, where, e.expected());
  }
}

}  // namespace gaittrust::io::detail
