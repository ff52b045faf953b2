#include "json_reader.hpp"

#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/text/text_file.hpp>
#include <vector>

#include "nesting_limit.hpp"

namespace gaittrust::io::detail {

namespace {

std::string line_of(std::string_view text, std::size_t byte) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(col);
}

// nlohmann's message without its "[json.exception...] parse error at line x, column y: " prefix.
std::string short_message(const std::string& what) {
  const auto pos = what.find(": ");
  std::string msg = pos == std::string::npos ? what : what.substr(pos + 2);
  return "expected valid JSON (" + msg + ")";
}

// nlohmann's DOM builder with each object's keys checked for duplicates as they arrive.
class DuplicateKeyCheckingSax {
 public:
  using json = nlohmann::json;
  explicit DuplicateKeyCheckingSax(const std::string& source) : source_(source) {}

  json result;

  bool null() { return dom_.null(); }
  bool boolean(bool v) { return dom_.boolean(v); }
  bool number_integer(json::number_integer_t v) { return dom_.number_integer(v); }
  bool number_unsigned(json::number_unsigned_t v) { return dom_.number_unsigned(v); }
  bool number_float(json::number_float_t v, const json::string_t& s) {
    return dom_.number_float(v, s);
  }
  bool string(json::string_t& v) { return dom_.string(v); }
  bool binary(json::binary_t& v) { return dom_.binary(v); }
  bool start_object(std::size_t n) {
    frames_.push_back(Frame{true, {}, {}});
    return dom_.start_object(n);
  }
  bool key(json::string_t& k) {
    Frame& f = frames_.back();
    f.key = k;
    if (!f.keys.insert(k).second) {
      throw InputError(source_, "key " + path(), "expected each key once, got a duplicate");
    }
    return dom_.key(k);
  }
  bool end_object() {
    frames_.pop_back();
    return dom_.end_object();
  }
  bool start_array(std::size_t n) {
    frames_.push_back(Frame{false, {}, {}});
    return dom_.start_array(n);
  }
  bool end_array() {
    frames_.pop_back();
    return dom_.end_array();
  }
  // A template, as nlohmann's: the DOM builder throws the exception as its own type (a parse
  // error with its byte, or out_of_range).
  template <class Exception>
  bool parse_error(std::size_t position, const std::string& token, const Exception& e) {
    return dom_.parse_error(position, token, e);
  }

 private:
  struct Frame {
    bool object;
    std::set<std::string> keys;
    std::string key;
  };
  // The key path of the current key, for the duplicate's message.
  std::string path() const {
    std::string p;
    for (const auto& f : frames_) {
      if (f.object && !f.key.empty()) {
        p += (p.empty() ? "" : ".") + f.key;
      }
    }
    return p;
  }

  const std::string& source_;
  nlohmann::detail::json_sax_dom_parser<json> dom_{result};
  std::vector<Frame> frames_;
};

}  // namespace

bool valid_utf8(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    int extra = 0;
    unsigned min = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      extra = 1;
      min = 0x80;
    } else if ((c & 0xF0) == 0xE0) {
      extra = 2;
      min = 0x800;
    } else if ((c & 0xF8) == 0xF0) {
      extra = 3;
      min = 0x10000;
    } else {
      return false;
    }
    if (i + extra >= text.size()) {
      return false;  // truncated sequence
    }
    unsigned code = c & (0x3F >> extra);
    for (int k = 1; k <= extra; ++k) {
      const auto d = static_cast<unsigned char>(text[i + k]);
      if ((d & 0xC0) != 0x80) {
        return false;
      }
      code = (code << 6) | (d & 0x3F);
    }
    if (code < min || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) {
      return false;
    }
    i += extra + 1;
  }
  return true;
}

std::string type_name(const nlohmann::json& value) {
  if (value.is_number()) {
    return "a number";
  }
  if (value.is_boolean()) {
    return "a boolean";
  }
  if (value.is_null()) {
    return "null";
  }
  if (value.is_string()) {
    return "a string";
  }
  if (value.is_array()) {
    return "an array";
  }
  return "an object";
}

nlohmann::json parse_json(std::string_view text, const std::string& source) {
  text = checked_text(text, source);
  // Bounded before parsing: nlohmann builds, copies and prints trees recursively.
  check_nesting(text, source, kMaxNestingDepth);
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
    throw InputError(source, "line 1", "expected a JSON document, got an empty file");
  }
  // Duplicate keys would silently keep the last value: reject them. A SAX handler over
  // nlohmann's own DOM builder, not parse()'s callback: the callback parser scans the enclosing
  // array at the end of every object (looking for discarded values), which made an array of n
  // objects take n^2 / 2 steps.
  DuplicateKeyCheckingSax sax(source);
  try {
    nlohmann::json::sax_parse(text.begin(), text.end(), &sax);
    return std::move(sax.result);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(source, line_of(text, e.byte), short_message(e.what()));
  } catch (const nlohmann::json::out_of_range& e) {
    // Number overflow ("1e999") carries no position: find the quoted token in the text.
    const std::string what = e.what();
    const auto q1 = what.find('\''), q2 = what.rfind('\'');
    std::string where;
    if (q1 != std::string::npos && q2 > q1) {
      const auto at = text.find(what.substr(q1 + 1, q2 - q1 - 1));
      if (at != std::string_view::npos) {
        where = line_of(text, at + 1);
      }
    }
    throw InputError(source, where, short_message(what));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source, "", short_message(e.what()));
  }
}

ObjectReader::ObjectReader(const nlohmann::json& value, std::string source, std::string path)
    : value_(&value), source_(std::move(source)), path_(std::move(path)) {
  if (!value.is_object()) {
    throw InputError(source_, path_.empty() ? "document" : "key " + path_,
                     "expected an object, got " + type_name(value));
  }
}

void ObjectReader::fail(const std::string& key, const std::string& expected) const {
  throw InputError(source_, "key " + key_path(key), expected);
}

bool ObjectReader::has(const std::string& key) const {
  return value_->contains(key);
}

const nlohmann::json& ObjectReader::get(const std::string& key) {
  if (!has(key)) {
    fail(key, "expected this key, it is missing");
  }
  used_.insert(key);
  return value_->at(key);
}

double ObjectReader::number(const std::string& key) {
  const auto& v = get(key);
  if (!v.is_number()) {
    fail(key, "expected a number, got " + type_name(v));
  }
  const double d = v.get<double>();
  if (!std::isfinite(d)) {
    fail(key, "expected a finite number");
  }
  return d;
}

double ObjectReader::number_or(const std::string& key, double fallback) {
  return has(key) ? number(key) : fallback;
}

std::optional<double> ObjectReader::nullable_number(const std::string& key) {
  if (!has(key)) {
    return std::nullopt;
  }
  if (get(key).is_null()) {
    return std::nullopt;
  }
  return number(key);
}

long long ObjectReader::integer(const std::string& key) {
  const auto& v = get(key);
  if (!v.is_number_integer()) {
    fail(key, "expected an integer, got " + type_name(v));
  }
  if (v.is_number_unsigned() && v.get<unsigned long long>() > 1ULL << 62) {
    fail(key, "expected a smaller integer");
  }
  return v.get<long long>();
}

long long ObjectReader::integer_or(const std::string& key, long long fallback) {
  return has(key) ? integer(key) : fallback;
}

std::string ObjectReader::string(const std::string& key) {
  const auto& v = get(key);
  if (!v.is_string()) {
    fail(key, "expected a string, got " + type_name(v));
  }
  return v.get<std::string>();
}

std::string ObjectReader::string_or(const std::string& key, const std::string& fallback) {
  return has(key) ? string(key) : fallback;
}

ObjectReader ObjectReader::object(const std::string& key) {
  return ObjectReader(get(key), source_, key_path(key));
}

void ObjectReader::finish(std::map<std::string, std::string>* user_keys) {
  for (const auto& [key, v] : value_->items()) {
    if (used_.count(key)) {
      continue;
    }
    if (key.rfind("x-", 0) == 0) {
      if (user_keys) {
        (*user_keys)[key_path(key)] = v.dump();
      }
      continue;
    }
    fail(key, "expected a key of this format, got an unknown one (user keys start with \"x-\")");
  }
}

void insert_user_keys(nlohmann::ordered_json& doc,
                      const std::map<std::string, std::string>& user_keys) {
  for (const auto& [path, text] : user_keys) {
    nlohmann::ordered_json* target = &doc;
    std::string rest = path;
    for (auto dot = rest.find('.'); dot != std::string::npos; dot = rest.find('.')) {
      target = &(*target)[rest.substr(0, dot)];
      rest = rest.substr(dot + 1);
    }
    (*target)[rest] = nlohmann::ordered_json::parse(text);
  }
}

}  // namespace gaittrust::io::detail
