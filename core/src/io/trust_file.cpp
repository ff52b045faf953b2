#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/io/atomic_file.hpp>
#include <gaittrust/io/number_format.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "json_reader.hpp"

namespace gaittrust::io {

namespace detail {
extern const std::string_view kTrustLookupSource;
}

namespace {

using J = nlohmann::ordered_json;
using detail::ObjectReader;

// ---- the document model shared by JSON, YAML and (flattened) CSV ----

J rule_to_json(const TrustRule& rule) {
  J r;
  switch (rule.kind) {
    case TrustRuleKind::threshold:
      r["threshold_deg"] = rule.threshold_deg;
      break;
    case TrustRuleKind::window:
      r["window"] = rule.window;
      break;
    case TrustRuleKind::smooth:
      r["full_deg"] = rule.full_deg;
      r["zero_deg"] = rule.zero_deg;
      break;
  }
  r["max_speed_deg_s"] = rule.max_speed_deg_s ? J(*rule.max_speed_deg_s) : J(nullptr);
  r["samples"] = rule.samples;
  return r;
}

J table_to_json(const TrustTable& t) {
  J doc;
  doc["format"] = kTrustFormat;
  doc["gait"] = t.gait;
  doc["sensor"] = t.sensor;
  doc["kind"] = t.kind == TrustKind::step ? "step" : "sampled";
  if (t.rule) {
    doc["rule"] = rule_to_json(*t.rule);
  }
  if (t.kind == TrustKind::step) {
    doc["default"] = t.default_trust;
    J list = J::array();
    for (const auto& iv : t.intervals) {
      list.push_back(J{{"begin", iv.begin}, {"end", iv.end}, {"trust", iv.trust}});
    }
    doc["intervals"] = list;
  } else {
    doc["samples"] = t.samples;
  }
  detail::insert_user_keys(doc, t.user_keys);
  return doc;
}

TrustRule rule_from_json(ObjectReader r) {
  TrustRule rule;
  const bool threshold = r.has("threshold_deg"), window = r.has("window");
  const bool smooth = r.has("full_deg") || r.has("zero_deg");
  if (int(threshold) + int(window) + int(smooth) != 1) {
    r.fail("threshold_deg",
           "expected exactly one rule: threshold_deg, window, or full_deg with zero_deg");
  }
  if (threshold) {
    rule.kind = TrustRuleKind::threshold;
    rule.threshold_deg = r.number("threshold_deg");
  } else if (window) {
    rule.kind = TrustRuleKind::window;
    rule.window = r.number("window");
  } else {
    rule.kind = TrustRuleKind::smooth;
    rule.full_deg = r.number("full_deg");
    rule.zero_deg = r.number("zero_deg");
  }
  rule.max_speed_deg_s = r.nullable_number("max_speed_deg_s");
  const long long s = r.integer_or("samples", kDefaultSamples);
  if (s < kMinSamples || s > kMaxSamples) {
    r.fail("samples", "expected an integer in 3..1000000");
  }
  rule.samples = static_cast<int>(s);
  r.finish(nullptr);
  return rule;
}

TrustTable table_from_json(const nlohmann::json& doc, const std::string& source) {
  ObjectReader root(doc, source, "");
  TrustTable t;
  const std::string format = root.string("format");
  if (format != kTrustFormat) {
    root.fail("format", "expected \"" + std::string(kTrustFormat) + "\", got \"" + format + "\"");
  }
  t.gait = root.string_or("gait", "");
  t.sensor = root.string_or("sensor", "head_camera");
  const std::string kind = root.string("kind");
  if (kind == "step") {
    t.kind = TrustKind::step;
  } else if (kind == "sampled") {
    t.kind = TrustKind::sampled;
  } else {
    root.fail("kind", "expected \"step\" or \"sampled\", got \"" + kind + "\"");
  }
  if (root.has("rule")) {
    t.rule = rule_from_json(root.object("rule"));
  }
  if (t.kind == TrustKind::step) {
    t.default_trust = root.number_or("default", 0.0);
    const auto& list = root.get("intervals");
    if (!list.is_array()) {
      root.fail("intervals", "expected an array, got " + detail::type_name(list));
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
      ObjectReader iv(list[i], source, "intervals[" + std::to_string(i) + "]");
      TrustInterval interval;
      interval.begin = iv.number("begin");
      interval.end = iv.number("end");
      interval.trust = iv.number_or("trust", 1.0);
      iv.finish(nullptr);
      t.intervals.push_back(interval);
    }
    if (root.has("samples")) {
      root.fail("samples", "expected no samples in a step table");
    }
  } else {
    const auto& list = root.get("samples");
    if (!list.is_array()) {
      root.fail("samples", "expected an array, got " + detail::type_name(list));
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (!list[i].is_number()) {
        root.fail("samples[" + std::to_string(i) + "]",
                  "expected a number, got " + detail::type_name(list[i]));
      }
      t.samples.push_back(list[i].get<double>());
    }
    if (root.has("intervals")) {
      root.fail("intervals", "expected no intervals in a sampled table");
    }
    if (root.has("default")) {
      root.fail("default", "expected no default in a sampled table");
    }
  }
  root.finish(&t.user_keys);
  validate(t, source);
  return t;
}

// ---- CSV ----

// A header value: bare when it has no space, quote, '=' or '#', else a JSON string.
std::string csv_value(const nlohmann::json& v) {
  if (v.is_string()) {
    const auto s = v.get<std::string>();
    if (!s.empty() && s.find_first_of(" \t\"=#\\") == std::string::npos) {
      return s;
    }
  }
  return v.dump();
}

std::string format_csv(const TrustTable& t) {
  const J doc = table_to_json(t);
  std::string out = "# " + std::string(kTrustFormat);
  for (const char* key : {"gait", "sensor", "kind", "default"}) {
    if (doc.contains(key)) {
      out += std::string(" ") + key + "=" + csv_value(doc[key]);
    }
  }
  if (doc.contains("rule")) {
    for (const auto& [k, v] : doc["rule"].items()) {
      out += " " + k + "=" + csv_value(v);
    }
  }
  for (const auto& [k, v] : t.user_keys) {
    out += " " + k + "=" + csv_value(J::parse(v));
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

double csv_number(const std::string& cell, const std::string& source, const std::string& where) {
  double v = 0.0;
  const char* b = cell.data();
  const char* e = b + cell.size();
  while (b < e && (*b == ' ' || *b == '\t')) {
    ++b;
  }
  while (e > b && (e[-1] == ' ' || e[-1] == '\t' || e[-1] == '\r')) {
    --e;
  }
  auto [ptr, ec] = std::from_chars(b, e, v);
  if (b == e || ec != std::errc() || ptr != e || !std::isfinite(v)) {
    throw InputError(source, where, "expected a finite number, got '" + cell + "'");
  }
  return v;
}

TrustTable parse_csv(std::string_view text, const std::string& source) {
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
  const std::set<std::string> rule_keys = {"threshold_deg", "window",          "full_deg",
                                           "zero_deg",      "max_speed_deg_s", "samples"};
  const std::string& head = lines[0];
  std::size_t i = prefix.size();
  while (i < head.size()) {
    while (i < head.size() && head[i] == ' ') {
      ++i;
    }
    if (i >= head.size()) {
      break;
    }
    const auto eq = head.find('=', i);
    if (eq == std::string::npos) {
      throw InputError(source, "line 1", "expected key=value, got '" + head.substr(i) + "'");
    }
    const std::string key = head.substr(i, eq - i);
    std::size_t j = eq + 1;
    std::string raw;
    if (j < head.size() && head[j] == '"') {
      std::size_t k = j + 1;
      while (k < head.size() && head[k] != '"') {
        k += head[k] == '\\' ? 2 : 1;
      }
      if (k >= head.size()) {
        throw InputError(source, "line 1", "expected a closing quote for " + key);
      }
      raw = head.substr(j, k - j + 1);
      j = k + 1;
    } else {
      const auto sp = head.find(' ', j);
      raw = head.substr(j, sp == std::string::npos ? std::string::npos : sp - j);
      j = sp == std::string::npos ? head.size() : sp;
    }
    if (!detail::valid_utf8(key) || !detail::valid_utf8(raw)) {
      throw InputError(source, "line 1", "expected UTF-8 text in the comment line");
    }
    nlohmann::json value;
    try {
      value = nlohmann::json::parse(raw);
    } catch (const nlohmann::json::exception&) {
      value = raw;  // a bare word is a string
    }
    if (doc.contains(key) || rule.contains(key)) {
      throw InputError(source, "line 1", "expected each key once, got " + key + " twice");
    }
    (rule_keys.count(key) ? rule[key] : doc[key]) = value;
    i = j;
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

// ---- YAML ----

void emit_yaml(YAML::Emitter& out, const J& v) {
  if (v.is_object()) {
    out << YAML::BeginMap;
    for (const auto& [k, x] : v.items()) {
      out << YAML::Key << k << YAML::Value;
      emit_yaml(out, x);
    }
    out << YAML::EndMap;
  } else if (v.is_array()) {
    const bool flat = std::all_of(v.begin(), v.end(), [](const J& x) { return x.is_primitive(); });
    out << (flat ? YAML::Flow : YAML::Block) << YAML::BeginSeq;
    for (const auto& x : v) {
      emit_yaml(out, x);
    }
    out << YAML::EndSeq;
  } else if (v.is_null()) {
    out << YAML::Null;
  } else if (v.is_boolean()) {
    out << v.get<bool>();
  } else if (v.is_number_integer()) {
    out << v.get<long long>();
  } else if (v.is_number()) {
    out << YAML::Value << format_number(v.get<double>());
  } else {
    out << YAML::DoubleQuoted << v.get<std::string>();
  }
}

std::string format_yaml(const TrustTable& t) {
  YAML::Emitter out;
  emit_yaml(out, table_to_json(t));
  return std::string(out.c_str()) + "\n";
}

// YAML scalars are untyped: plain ones that read as null, bool or number become those.
nlohmann::json yaml_to_json(const YAML::Node& node, const std::string& path,
                            std::map<std::string, int>& lines) {
  lines[path] = node.Mark().line + 1;
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return nullptr;
    case YAML::NodeType::Sequence: {
      nlohmann::json a = nlohmann::json::array();
      for (std::size_t i = 0; i < node.size(); ++i) {
        a.push_back(yaml_to_json(node[i], path + "[" + std::to_string(i) + "]", lines));
      }
      return a;
    }
    case YAML::NodeType::Map: {
      nlohmann::json o = nlohmann::json::object();
      for (const auto& kv : node) {
        // Only plain scalar keys: "? [a, b]" (a complex key) or "? " (a null key) is not a name.
        if (!kv.first.IsScalar()) {
          throw InputError("", "line " + std::to_string(kv.first.Mark().line + 1),
                           "expected a plain key");
        }
        const std::string key = kv.first.Scalar();
        if (!detail::valid_utf8(key)) {
          throw InputError("", "line " + std::to_string(kv.first.Mark().line + 1),
                           "expected UTF-8 text");
        }
        const std::string sub = path.empty() ? key : path + "." + key;
        if (o.contains(key)) {
          throw InputError("", "line " + std::to_string(kv.first.Mark().line + 1) + ", key " + sub,
                           "expected each key once, got a duplicate");
        }
        o[key] = yaml_to_json(kv.second, sub, lines);
      }
      return o;
    }
    case YAML::NodeType::Scalar: {
      const std::string s = node.Scalar();
      if (!detail::valid_utf8(s)) {
        throw InputError("", "line " + std::to_string(node.Mark().line + 1), "expected UTF-8 text");
      }
      if (node.Tag() == "!") {
        return s;  // quoted
      }
      if (s == "~" || s == "null" || s == "Null" || s == "NULL") {
        return nullptr;
      }
      if (s == "true" || s == "True") {
        return true;
      }
      if (s == "false" || s == "False") {
        return false;
      }
      if (s == ".nan" || s == ".NaN" || s == ".inf" || s == "-.inf" || s == ".Inf" ||
          s == "-.Inf") {
        return std::numeric_limits<double>::quiet_NaN();  // rejected as not finite
      }
      long long iv = 0;
      auto [ip, iec] = std::from_chars(s.data(), s.data() + s.size(), iv);
      if (iec == std::errc() && ip == s.data() + s.size()) {
        return iv;
      }
      double dv = 0.0;
      auto [dp, dec] = std::from_chars(s.data(), s.data() + s.size(), dv);
      if (dec == std::errc() && dp == s.data() + s.size()) {
        return dv;
      }
      if (dec == std::errc::result_out_of_range) {
        return std::numeric_limits<double>::infinity();
      }
      return s;
    }
    default:
      return nullptr;
  }
}

TrustTable parse_yaml(std::string_view text, const std::string& source) {
  YAML::Node node;
  try {
    node = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    throw InputError(source, "line " + std::to_string(e.mark.line + 1),
                     "expected valid YAML (" + e.msg + ")");
  }
  if (!node.IsMap()) {
    throw InputError(source, "line 1", "expected a YAML mapping of the trust table's keys");
  }
  std::map<std::string, int> lines;
  nlohmann::json doc;
  try {
    doc = yaml_to_json(node, "", lines);
  } catch (const InputError& e) {
    throw e.with_source(source);
  } catch (const YAML::Exception& e) {
    throw InputError(source, "line " + std::to_string(e.mark.line + 1),
                     "expected valid YAML (" + e.msg + ")");
  }
  try {
    return table_from_json(doc, source);
  } catch (const InputError& e) {
    std::string where = e.where();
    if (where.rfind("key ", 0) == 0) {
      // The deepest recorded key path that the message names gives the line.
      std::string path = where.substr(4);
      while (!path.empty() && !lines.count(path)) {
        const auto cut = path.find_last_of(".[");
        path = cut == std::string::npos ? "" : path.substr(0, cut);
      }
      where = "line " + std::to_string(lines.count(path) ? lines[path] : 1) + ", " + where;
    }
    throw InputError(source, where, e.expected());
  }
}

// ---- C++ ----

std::string identifier(const std::string& s) {
  std::string id;
  for (char c : s) {
    id += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  }
  if (id.empty() || std::isdigit(static_cast<unsigned char>(id[0]))) {
    id = "t_" + id;
  }
  return id;
}

std::string format_cpp(const TrustTable& t) {
  std::string out;
  out += "// Trust table generated by gaittrust (format " + std::string(kTrustFormat) + ").\n";
  out += "// gait: " + t.gait + ", sensor: " + t.sensor +
         ", kind: " + (t.kind == TrustKind::step ? "step" : "sampled") + "\n";
  if (t.rule) {
    out += "// rule: " + rule_to_json(*t.rule).dump() + "\n";
  }
  const std::string ns = identifier(t.gait.empty() ? "table" : t.gait) + "_" + identifier(t.sensor);
  out += "// Use: gaittrust_tables::" + ns + "::trust(phase), phase in cycles (any real number).\n";
  out += "// Self-contained: C++11 or later, no allocation, no I/O.\n";
  out += "#pragma once\n\n";
  out += detail::kTrustLookupSource;
  out += "\nnamespace gaittrust_tables {\nnamespace " + ns + " {\n\n";
  if (t.kind == TrustKind::step) {
    out += "static constexpr double kDefaultTrust = " + format_number(t.default_trust) + ";\n";
    out += "static constexpr std::size_t kIntervalCount = " + std::to_string(t.intervals.size()) +
           ";\n";
    out += "// {begin, end, trust}: half-open phase intervals; begin > end wraps through 0.\n";
    out += "static constexpr gaittrust::lookup::StepInterval kIntervals[] = {\n";
    if (t.intervals.empty()) {
      out += "    {0.0, 0.0, 0.0},  // placeholder: the table has no interval\n";
    }
    for (const auto& iv : t.intervals) {
      out += "    {" + format_number(iv.begin) + ", " + format_number(iv.end) + ", " +
             format_number(iv.trust) + "},\n";
    }
    out += "};\n\ninline double trust(double phase) {\n";
    out +=
        "  return gaittrust::lookup::step_trust(kIntervals, kIntervalCount, kDefaultTrust, "
        "phase);\n}\n";
  } else {
    out +=
        "static constexpr std::size_t kSampleCount = " + std::to_string(t.samples.size()) + ";\n";
    out += "// G at phase i / kSampleCount, linearly interpolated, periodic.\n";
    out += "static constexpr double kSamples[] = {\n";
    for (std::size_t i = 0; i < t.samples.size(); ++i) {
      out += (i % 8 == 0 ? "    " : " ") + format_number(t.samples[i]) + ",";
      if (i % 8 == 7 || i + 1 == t.samples.size()) {
        out += "\n";
      }
    }
    out += "};\n\ninline double trust(double phase) {\n";
    out += "  return gaittrust::lookup::sampled_trust(kSamples, kSampleCount, phase);\n}\n";
  }
  out += "\n}  // namespace " + ns + "\n}  // namespace gaittrust_tables\n";
  return out;
}

}  // namespace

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
      return table_to_json(table).dump(2) + "\n";
    case TrustFileFormat::csv:
      return format_csv(table);
    case TrustFileFormat::yaml:
      return format_yaml(table);
    case TrustFileFormat::cpp:
      return format_cpp(table);
  }
  return {};
}

void write_trust_file(const std::string& path, const TrustTable& table, TrustFileFormat format) {
  write_file_atomically(path, format_trust(table, format));
}

TrustTable parse_trust(std::string_view text, const std::string& source) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) {
    throw InputError(source, "line 1",
                     "expected a trust table (JSON, CSV or YAML), got an empty file");
  }
  if (text[first] == '{') {
    return table_from_json(detail::parse_json(text, source), source);
  }
  if (text.substr(first).rfind("# " + std::string(kTrustFormat), 0) == 0) {
    return parse_csv(text, source);
  }
  return parse_yaml(text, source);
}

TrustTable read_trust_file(const std::string& path) {
  return parse_trust(read_text_file(path), path);
}

}  // namespace gaittrust::io
