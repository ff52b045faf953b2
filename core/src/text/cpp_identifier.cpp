#include "cpp_identifier.hpp"

#include <cctype>

namespace gaittrust::io::detail {

std::string cpp_identifier(const std::string& name) {
  std::string id;
  for (char c : name) {
    id += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  }
  if (id.empty() || std::isdigit(static_cast<unsigned char>(id[0]))) {
    id = "t_" + id;
  }
  return id;
}

}  // namespace gaittrust::io::detail
