#pragma once
// How many associated pose pairs the trajectory metrics (metrics.hpp) need, asked by the CLI and
// by Python alike, so that too few is one error everywhere rather than an RMSE of 0.
#include <cstddef>
#include <gaittrust/slam/metrics.hpp>
#include <string>

namespace gaittrust {

// Enough associated pairs for a metric (1, or 3 with an alignment: Umeyama needs 3), else
// InputError(source, "", ...) with the count and what to check (`window_name`, the association
// window's option). The CLI and Python ask the same.
void check_enough_pairs(std::size_t pairs, Alignment alignment, const std::string& source,
                        const std::string& window_name);
// More associated pairs than the RPE's `delta`, else InputError(delta_name, "", ...).
void check_rpe_delta(std::size_t pairs, long long delta, const std::string& delta_name);

}  // namespace gaittrust
