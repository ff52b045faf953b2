#pragma once
// The JSON that `ate` and `rpe` print (cli.md); `replay` reports embed exactly the same objects.
#include <gaittrust/slam/metrics.hpp>
#include <nlohmann/json.hpp>

namespace gaittrust::cli {

nlohmann::ordered_json ate_json(const AteResult& r);
nlohmann::ordered_json rpe_json(const RpeResult& r);

}  // namespace gaittrust::cli
