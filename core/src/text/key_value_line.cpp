#include "key_value_line.hpp"

#include <gaittrust/error.hpp>
#include <set>

#include "json_reader.hpp"

namespace gaittrust::io::detail {

std::string key_value_item(const std::string& key, const nlohmann::json& value) {
  if (value.is_string()) {
    const auto s = value.get<std::string>();
    if (!s.empty() && s.find_first_of(" \t\"=#\\") == std::string::npos &&
        !nlohmann::json::accept(s)) {
      return " " + key + "=" + s;
    }
  }
  return " " + key + "=" + value.dump();
}

std::vector<std::pair<std::string, nlohmann::json>> parse_key_value_line(const std::string& line,
                                                                         const std::string& prefix,
                                                                         const std::string& source,
                                                                         const std::string& where) {
  if (line.rfind(prefix, 0) != 0) {
    throw InputError(source, where, "expected the comment line '" + prefix + " key=value ...'");
  }
  if (!valid_utf8(line)) {
    throw InputError(source, where, "expected UTF-8 text in the comment line");
  }
  std::vector<std::pair<std::string, nlohmann::json>> out;
  std::set<std::string> seen;
  std::size_t i = prefix.size();
  while (i < line.size()) {
    if (line[i] == ' ') {
      ++i;
      continue;
    }
    const auto eq = line.find('=', i);
    const auto space = line.find(' ', i);
    if (eq == std::string::npos || (space != std::string::npos && space < eq)) {
      throw InputError(source, where,
                       "expected key=value, got '" + line.substr(i, space - i) + "'");
    }
    const std::string key = line.substr(i, eq - i);
    if (key.empty()) {
      throw InputError(source, where, "expected a key before '='");
    }
    std::size_t j = eq + 1;
    std::string raw;
    if (j < line.size() && line[j] == '"') {
      std::size_t k = j + 1;
      while (k < line.size() && line[k] != '"') {
        k += line[k] == '\\' ? 2 : 1;
      }
      if (k >= line.size()) {
        throw InputError(source, where, "expected a closing quote for " + key);
      }
      raw = line.substr(j, k - j + 1);
      j = k + 1;
    } else {
      const auto end = line.find(' ', j);
      raw = line.substr(j, end == std::string::npos ? std::string::npos : end - j);
      j = end == std::string::npos ? line.size() : end;
    }
    if (!seen.insert(key).second) {
      throw InputError(source, where, "expected each key once, got " + key + " twice");
    }
    nlohmann::json value;
    if (nlohmann::json::accept(raw)) {
      value = nlohmann::json::parse(raw);
    } else if (!raw.empty() && raw[0] == '"') {
      throw InputError(source, where, "expected a JSON string for " + key + ", got " + raw);
    } else {
      value = raw;  // a bare word is a string
    }
    out.emplace_back(key, std::move(value));
    i = j;
  }
  return out;
}

}  // namespace gaittrust::io::detail
