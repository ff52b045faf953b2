#include <gaittrust/io/optimization_json.hpp>
#include <nlohmann/json.hpp>

namespace gaittrust::io {

std::string format_optimization_json(const GraphOptimizationResult& r) {
  nlohmann::ordered_json robust{{"kind", robust_kernel_name(r.robust)}, {"width", nullptr}};
  if (r.robust != RobustKernel::none) {
    robust["width"] = r.robust_width;
  }
  const nlohmann::ordered_json j{{"dimension", r.dimension},   {"vertices", r.vertices},
                                 {"edges", r.edges},           {"chi2_initial", r.chi2_initial},
                                 {"chi2_final", r.chi2_final}, {"iterations", r.iterations},
                                 {"converged", r.converged},   {"time_s", r.time_s},
                                 {"robust", std::move(robust)}};
  return j.dump();
}

}  // namespace gaittrust::io
