#include <charconv>
#include <cmath>
#include <cstdlib>
#include <gaittrust/text/python_float.hpp>
#include <string>

namespace gaittrust::io {

std::string format_python_float(double value) {
  if (std::isnan(value)) {
    return "nan";
  }
  if (std::isinf(value)) {
    return value < 0 ? "-inf" : "inf";
  }
  // The shortest round-trip digits, as "d.ddde[+-]x".
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::scientific);
  std::string sci(buf, res.ptr);
  std::string sign;
  if (sci[0] == '-') {
    sign = "-";
    sci.erase(0, 1);
  }
  const auto e = sci.find('e');
  std::string digits = sci.substr(0, e);
  const int exp10 = std::atoi(sci.c_str() + e + 1);
  if (digits.size() > 1) {
    digits.erase(1, 1);  // the '.'
  }
  // Python (float_repr_style 'short'): positional when -4 <= exp10 < 16, else scientific.
  if (exp10 < -4 || exp10 >= 16) {
    std::string out = sign + digits.substr(0, 1);
    if (digits.size() > 1) {
      out += "." + digits.substr(1);
    }
    const int a = std::abs(exp10);
    out += exp10 < 0 ? "e-" : "e+";
    if (a < 10) {
      out += '0';  // two exponent digits at least, as Python
    }
    out += std::to_string(a);
    return out;
  }
  const int point = exp10 + 1;  // digits before the decimal point
  std::string out;
  if (point <= 0) {
    // Piece by piece: GCC 12 warns falsely (-Wrestrict) on "0." + std::string(...).
    out = "0.";
    out.append(static_cast<std::size_t>(-point), '0');
    out += digits;
  } else if (static_cast<std::size_t>(point) >= digits.size()) {
    out = digits;
    out.append(static_cast<std::size_t>(point) - digits.size(), '0');
    out += ".0";
  } else {
    out = digits.substr(0, static_cast<std::size_t>(point)) + "." +
          digits.substr(static_cast<std::size_t>(point));
  }
  return sign + out;
}

}  // namespace gaittrust::io
