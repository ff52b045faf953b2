#pragma once
// Strict reading of JSON objects (internal): every key is either consumed or an "x-" user key;
// anything else is an error naming the key path. Errors are InputError(source, "key PATH", ...).
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <string_view>

namespace gaittrust::io::detail {

// Parses JSON; syntax errors and duplicate keys become InputError with the line.
nlohmann::json parse_json(std::string_view text, const std::string& source);

class ObjectReader {
 public:
  // `path` is the object's key path ("" for the root); throws if `value` is not an object.
  ObjectReader(const nlohmann::json& value, std::string source, std::string path);

  bool has(const std::string& key) const;
  const nlohmann::json& get(const std::string& key);  // required
  double number(const std::string& key);              // required, finite
  double number_or(const std::string& key, double fallback);
  std::optional<double> nullable_number(const std::string& key);  // missing or null: none
  long long integer(const std::string& key);
  long long integer_or(const std::string& key, long long fallback);
  std::string string(const std::string& key);
  std::string string_or(const std::string& key, const std::string& fallback);
  ObjectReader object(const std::string& key);
  // Errors on unknown keys; stores "x-" keys into user_keys by key path.
  void finish(std::map<std::string, std::string>* user_keys);

  std::string key_path(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }
  [[noreturn]] void fail(const std::string& key, const std::string& expected) const;
  const std::string& source() const { return source_; }

 private:
  const nlohmann::json* value_;
  std::string source_;
  std::string path_;
  std::set<std::string> used_;
};

// Puts user keys ("robot.x-serial" -> JSON text) back into a JSON document.
void insert_user_keys(nlohmann::ordered_json& doc,
                      const std::map<std::string, std::string>& user_keys);

// Whether bytes are well-formed UTF-8 (JSON strings must be; CSV and YAML text is checked).
bool valid_utf8(std::string_view text);

// The JSON type name of a value, for messages.
std::string type_name(const nlohmann::json& value);

}  // namespace gaittrust::io::detail
