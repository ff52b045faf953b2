#include "text/tokens.hpp"

#include <charconv>
#include <cmath>

namespace gaittrust::io::detail {

namespace {

bool is_white_space(char c) {
  return c == ' ' || c == '\t' || c == '\r';
}

}  // namespace

void split_fields(std::string_view line, std::vector<std::string_view>& out,
                  Separators separators) {
  out.clear();
  const bool commas = separators == Separators::white_space_and_commas;
  auto separator = [commas](char c) { return is_white_space(c) || (commas && c == ','); };
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && separator(line[i])) {
      ++i;
    }
    std::size_t j = i;
    while (j < line.size() && !separator(line[j])) {
      ++j;
    }
    if (j > i) {
      out.push_back(line.substr(i, j - i));
    }
    i = j;
  }
}

std::vector<std::string_view> split_fields(std::string_view line, Separators separators) {
  std::vector<std::string_view> out;
  split_fields(line, out, separators);
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_white_space(s.front())) {
    s.remove_prefix(1);
  }
  while (!s.empty() && is_white_space(s.back())) {
    s.remove_suffix(1);
  }
  return s;
}

bool parse_number(std::string_view s, double& out) {
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size()) {
    return false;
  }
  out = v;
  return true;
}

bool parse_finite(std::string_view s, double& out) {
  double v = 0.0;
  if (!parse_number(s, v) || !std::isfinite(v)) {
    return false;
  }
  out = v;
  return true;
}

bool parse_timestamp_s(std::string_view s, double& out) {
  double v = 0.0;
  if (!parse_finite(s, v) || std::fabs(v) > kMaxAbsTimestamp_s) {
    return false;
  }
  out = v;
  return true;
}

bool parse_integer(std::string_view s, long long& out) {
  long long v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size()) {
    return false;
  }
  out = v;
  return true;
}

void split_cells(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    out.push_back(trim(line.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) {
      return;
    }
    start = comma + 1;
  }
}

}  // namespace gaittrust::io::detail
