#include <charconv>
#include <gaittrust/io/number_format.hpp>

namespace gaittrust::io {

std::string format_number(double value) {
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof(buf), value);
  return std::string(buf, result.ptr);
}

}  // namespace gaittrust::io
