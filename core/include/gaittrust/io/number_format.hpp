#pragma once
// Numbers print in their shortest form that reads back to the same double.
#include <string>

namespace gaittrust::io {

std::string format_number(double value);

}  // namespace gaittrust::io
