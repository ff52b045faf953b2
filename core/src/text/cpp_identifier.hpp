#pragma once
// A C++ identifier from a gait or sensor name, for the namespaces of the emitted C++ tables.
#include <string>

namespace gaittrust::io::detail {

// Characters other than letters and digits become '_'; a name that is empty or starts with a digit
// gets a "t_" prefix.
std::string cpp_identifier(const std::string& name);

}  // namespace gaittrust::io::detail
