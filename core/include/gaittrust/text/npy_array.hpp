#pragma once
// NumPy's .npy format, version 1.0 (what np.save writes for a float64 array): the magic
// "\x93NUMPY", the header dict {'descr': '<f8', 'fortran_order': False, 'shape': (...), } padded
// with spaces to a multiple of 64 bytes and ended by '\n', then the values, little-endian, C order.
#include <cstddef>
#include <string>
#include <vector>

namespace gaittrust::io {

// `values` in row-major order; the product of `shape` must equal values.size().
std::string format_npy_float64(const std::vector<double>& values,
                               const std::vector<std::size_t>& shape);

}  // namespace gaittrust::io
