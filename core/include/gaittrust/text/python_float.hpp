#pragma once
// Python's repr() of a float ("1.0", "0.0001", "1e-05", "1.5e+16", "nan", "inf"): what evo's
// json.dumps writes into a result zip and what its titles show, so ours read the same.
#include <string>

namespace gaittrust::io {

std::string format_python_float(double value);

}  // namespace gaittrust::io
