#pragma once
// evo's command forms, `tum|kitti|euroc REF EST [evo's options]`, as subcommands of `ape`, `ate`
// (both evo_ape) and `rpe` (evo_rpe): evo's defaults, the statistics block on standard output,
// the result zip of --save_results and a PNG figure with --plot F.png (docs/cli.md).
#include <CLI/CLI.hpp>

namespace gaittrust::cli {

enum class EvoMetric { ape, rpe };

// Adds the subcommands tum, kitti and euroc to `parent`.
void add_evo_forms(CLI::App& parent, EvoMetric metric);

}  // namespace gaittrust::cli
