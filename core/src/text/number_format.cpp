#include <charconv>
#include <gaittrust/text/number_format.hpp>

namespace gaittrust::io {

std::string format_number(double value) {
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof(buf), value);
  return std::string(buf, result.ptr);
}

std::string format_real(double value) {
  std::string s = format_number(value);
  if (s.find_first_of(".in") != std::string::npos) {
    return s;  // has a point already, or is inf/nan
  }
  const auto e = s.find('e');
  s.insert(e == std::string::npos ? s.size() : e, ".0");
  return s;
}

}  // namespace gaittrust::io
