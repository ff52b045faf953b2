#include "nesting_limit.hpp"

#include <algorithm>
#include <gaittrust/error.hpp>

namespace gaittrust::io::detail {

namespace {

[[noreturn]] void too_deep(const std::string& source, std::size_t line, std::size_t max_depth) {
  throw InputError(
      source, "line " + std::to_string(line),
      "expected arrays and objects nested at most " + std::to_string(max_depth) + " deep");
}

}  // namespace

void check_nesting(std::string_view text, const std::string& source, std::size_t max_depth) {
  std::size_t depth = 0, line = 1;
  char quote = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
    }
    if (quote != 0) {
      if (c == '\\' && quote == '"') {
        ++i;  // an escaped character, never the closing quote
      } else if (c == quote) {
        quote = 0;
      }
      continue;
    }
    if (c == '"') {
      quote = c;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) {
        too_deep(source, line, max_depth);
      }
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

void check_yaml_nesting(std::string_view text, const std::string& source, std::size_t max_depth) {
  check_nesting(text, source, max_depth);
  std::size_t line = 1;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    std::size_t column = 0;
    for (std::size_t i = start; i < end; ++i) {
      const char c = text[i];
      if (c == ' ' || c == '\t' || (c == '-' && i + 1 < end && text[i + 1] == ' ')) {
        ++column;
        continue;
      }
      break;
    }
    if (column > 2 * max_depth) {
      too_deep(source, line, max_depth);
    }
    start = end + 1;
    ++line;
  }
}

}  // namespace gaittrust::io::detail
