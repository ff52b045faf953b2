#include <cstdint>
#include <cstring>
#include <gaittrust/text/npy_array.hpp>
#include <stdexcept>

namespace gaittrust::io {

std::string format_npy_float64(const std::vector<double>& values,
                               const std::vector<std::size_t>& shape) {
  std::size_t count = 1;
  std::string dims;
  for (std::size_t d : shape) {
    count *= d;
    dims += (dims.empty() ? "" : ", ") + std::to_string(d);
  }
  if (count != values.size()) {
    throw std::invalid_argument("npy shape does not match the number of values");
  }
  if (shape.size() == 1) {
    dims += ",";  // a Python 1-tuple
  }
  std::string header = "{'descr': '<f8', 'fortran_order': False, 'shape': (" + dims + "), }";
  // magic (6) + version (2) + header length (2) + header, a multiple of 64 with the '\n'.
  const std::size_t total = 10 + header.size() + 1;
  header.append((64 - total % 64) % 64, ' ');
  header += '\n';
  std::string out("\x93NUMPY\x01\x00", 8);
  out += static_cast<char>(header.size() & 0xff);
  out += static_cast<char>((header.size() >> 8) & 0xff);
  out += header;
  for (double v : values) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    for (int b = 0; b < 8; ++b) {
      out += static_cast<char>((bits >> (8 * b)) & 0xff);
    }
  }
  return out;
}

}  // namespace gaittrust::io
