#include <gaittrust/text/output_path.hpp>

namespace gaittrust::io {

std::string normalize_output_path(const std::string& path) {
  const auto last = path.find_last_not_of('/');
  if (last == std::string::npos) {
    return path.empty() ? path : "/";
  }
  return path.substr(0, last + 1);
}

}  // namespace gaittrust::io
