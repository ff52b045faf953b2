#pragma once
// The ATE and RPE JSON objects as nlohmann trees (internal): the reports that embed them build
// and read them here, so the keys are spelled once.
#include <gaittrust/slam/metrics.hpp>
#include <nlohmann/json.hpp>

#include "text/json_reader.hpp"

namespace gaittrust::io::detail {

nlohmann::ordered_json ate_json(const AteResult& r);
nlohmann::ordered_json rpe_json(const RpeResult& r);

// Strict readers: every key required, no other key (errors name the key path).
AteResult read_ate_json(ObjectReader& object);
RpeResult read_rpe_json(ObjectReader& object);

}  // namespace gaittrust::io::detail
