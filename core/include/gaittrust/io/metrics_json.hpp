#pragma once
// The JSON objects of trajectory metrics (cli.md): what `ate` and `rpe` print, and exactly what
// the replay and simulation reports embed, so one can be checked against the other.
#include <gaittrust/slam/metrics.hpp>
#include <string>

namespace gaittrust::io {

// One-line JSON objects, without a trailing newline:
// {"pairs","rmse_m","mean_m","median_m","max_m","scale"}.
std::string format_ate_json(const AteResult& r);
// {"pairs","trans_rmse_m","trans_mean_m","trans_max_m","rot_rmse_deg"}.
std::string format_rpe_json(const RpeResult& r);

}  // namespace gaittrust::io
