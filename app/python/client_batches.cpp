#include "client_batches.hpp"

#include <algorithm>
#include <gaittrust/error.hpp>
#include <string>

namespace py = pybind11;

namespace gaittrust::python {

ClientBatches::ClientBatches(const py::object& client, const char* function) : client_(client) {
  for (const char* method : {"map", "gather", "nthreads"}) {
    if (!py::hasattr(client, method)) {
      throw InputError(function, "client",
                       std::string("expected a dask.distributed Client (no ") + method + "())");
    }
  }
  std::size_t total = 0;
  for (const auto& item : client.attr("nthreads")().cast<py::dict>()) {
    total += item.second.cast<std::size_t>();
  }
  threads_ = std::max<std::size_t>(total, 1);
}

std::vector<std::pair<std::size_t, std::size_t>> ClientBatches::split(std::size_t n) const {
  const std::size_t parts = std::min(n, threads_);
  std::vector<std::pair<std::size_t, std::size_t>> out;
  std::size_t begin = 0;
  for (std::size_t p = 0; p < parts; ++p) {
    const std::size_t size = n / parts + (p < n % parts ? 1 : 0);
    out.emplace_back(begin, begin + size);
    begin += size;
  }
  return out;
}

py::list ClientBatches::map(const py::object& task, const py::list& parts) const {
  // pure=False: every call is new work (Dask would otherwise reuse results by the arguments).
  const py::object futures = client_.attr("map")(task, parts, py::arg("pure") = false);
  return client_.attr("gather")(futures).cast<py::list>();
}

}  // namespace gaittrust::python
