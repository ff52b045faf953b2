#include <gaittrust/error.hpp>
#include <string_view>

namespace gaittrust {

namespace {

// A message is one readable line whatever the input held: control bytes (a NUL would cut the
// line short in a terminal or a C string) are escaped, and a quoted token or a whole part longer
// than a screen is cut with its length said, so a 100 MB token does not become a 100 MB message.
constexpr std::size_t kMaxQuotedChars = 64;
constexpr std::size_t kMaxPartChars = 1000;

std::string escaped(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      static constexpr char hex[] = "0123456789abcdef";
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 15];
    } else {
      out += c;
    }
  }
  return out;
}

std::string cut(std::string_view text, std::size_t max_chars) {
  if (text.size() <= max_chars) {
    return std::string(text);
  }
  return std::string(text.substr(0, max_chars)) + "... (" + std::to_string(text.size()) +
         " bytes in all)";
}

std::string readable(std::string_view text) {
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    const auto open = text.find('\'', i);
    const auto close = open == std::string_view::npos ? open : text.find('\'', open + 1);
    if (close == std::string_view::npos) {
      out += text.substr(i);
      break;
    }
    out += text.substr(i, open + 1 - i);
    const std::string_view token = text.substr(open + 1, close - open - 1);
    if (token.size() > kMaxQuotedChars) {
      out += std::string(token.substr(0, kMaxQuotedChars)) + "...' (" +
             std::to_string(token.size()) + " bytes";
      out += ")";
      i = close + 1;
      continue;
    }
    out += token;
    out += '\'';
    i = close + 1;
  }
  return escaped(cut(out, kMaxPartChars));
}

std::string compose(const std::string& source, const std::string& where,
                    const std::string& expected) {
  std::string message = source;
  if (!where.empty()) {
    message += ": " + where;
  }
  message += ": " + expected;
  return message;
}

}  // namespace

InputError::InputError(std::string source, std::string where, std::string expected)
    : std::runtime_error(compose(readable(source), readable(where), readable(expected))),
      source_(std::move(source)),
      where_(std::move(where)),
      expected_(readable(expected)) {}

InputError InputError::with_source(std::string source) const {
  return InputError(std::move(source), where_, expected_);
}

}  // namespace gaittrust
