#pragma once
// Numbers print in their shortest form that reads back to the same double.
#include <string>

namespace gaittrust::io {

std::string format_number(double value);

// The same, always with a decimal point ("1.0", "1.0e-06", "0.25"), so that YAML 1.1 readers
// (PyYAML, rosparam) take it for a float and not an integer or a string: a YAML 1.1 float needs a
// '.' in its mantissa. Infinities and NaN keep format_number's text.
std::string format_real(double value);

}  // namespace gaittrust::io
