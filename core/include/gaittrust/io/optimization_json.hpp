#pragma once
// The JSON object of a pose-graph optimisation (cli.md): what `graph optimize` reports, and what
// a replay report embeds for each optimised side.
#include <gaittrust/slam/graph_optimizer.hpp>
#include <string>

namespace gaittrust::io {

// One line, no trailing newline: {"dimension", "vertices", "edges", "chi2_initial",
// "chi2_final", "iterations", "converged", "time_s", "robust": {"kind", "width"}}; the width is
// null without a kernel.
std::string format_optimization_json(const GraphOptimizationResult& r);

}  // namespace gaittrust::io
