#pragma once
// Where `trust` and `timing` get their curve: a gait file (`--gait`, computed at `--samples`) or
// a curve CSV (`--curve`, the model's or a recorded one, read strictly; its rows are the samples).
#include <CLI/CLI.hpp>
#include <gaittrust/model/curve.hpp>
#include <optional>
#include <string>

#include "cli/common.hpp"

namespace gaittrust::cli {

struct CurveSource {
  DeviationCurve curve;
  std::string name;                    // the gait's name; empty for a curve CSV
  std::optional<double> cycles_per_s;  // the rate a curve CSV's speeds are at, when it says
  bool from_csv = false;
};

// Exactly one of --gait (or --preset) and --curve (InputError otherwise); --samples only with a
// gait.
CurveSource load_curve_source(const GaitArgument& gait, const CLI::Option* curve_option,
                              const std::string& curve_path, const CLI::Option* samples_option,
                              long long samples);

}  // namespace gaittrust::cli
