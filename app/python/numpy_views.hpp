#pragma once
// numpy arrays over C++ vectors without a copy: the vector is moved to the heap and a capsule
// owned by the array frees it, so curve() and sweep() hand their buffers to Python as they are.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <utility>
#include <vector>

namespace gaittrust::python {

template <typename T>
pybind11::array_t<T> to_numpy(std::vector<T>&& values, std::vector<pybind11::ssize_t> shape = {}) {
  auto* owned = new std::vector<T>(std::move(values));
  pybind11::capsule free_when_done(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  if (shape.empty()) {
    shape.push_back(static_cast<pybind11::ssize_t>(owned->size()));
  }
  return pybind11::array_t<T>(shape, owned->data(), free_when_done);
}

}  // namespace gaittrust::python
