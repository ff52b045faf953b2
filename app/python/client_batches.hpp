#pragma once
// Work handed to a dask.distributed Client (optimize's and sweep's client=): the work is cut into
// contiguous parts, one per worker thread of the cluster, mapped with Client.map and gathered in
// order, so the result is the local run's, part after part. Needs the GIL.
#include <pybind11/pybind11.h>

#include <cstddef>
#include <utility>
#include <vector>

namespace gaittrust::python {

class ClientBatches {
 public:
  // InputError naming `function` when `client` lacks map, gather or nthreads (not a Client).
  ClientBatches(const pybind11::object& client, const char* function);
  // [begin, end) ranges covering 0..n in order: at most one per worker thread, sizes within 1.
  std::vector<std::pair<std::size_t, std::size_t>> split(std::size_t n) const;
  // task(part) for every part, on the cluster; the results in the parts' order.
  pybind11::list map(const pybind11::object& task, const pybind11::list& parts) const;
  std::size_t threads() const { return threads_; }

 private:
  pybind11::object client_;
  std::size_t threads_ = 1;
};

}  // namespace gaittrust::python
