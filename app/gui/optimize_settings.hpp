#pragma once
// What the Optimise panel's fields hold before Run: the keys and ranges to vary, the objectives,
// the constraints (as `optimize --constraint` spells them), the population, generations and seed.
// The panel's own state (FieldState), not the document's; a Run copies it into its action.
#include <string>
#include <vector>

#include "optimize/trust_objectives.hpp"

namespace gaittrust::gui {

struct OptimizeVaryRow {
  std::string key;  // a real-valued gait key of the registry
  double lo = 0.0, hi = 0.0;
  bool operator==(const OptimizeVaryRow&) const = default;
};

struct OptimizeSettings {
  // docs/optimise.md's example front: sidewind's two amplitudes (0.6 each) inside their ranges.
  std::vector<OptimizeVaryRow> vary{{"lateral.amplitude_rad", 0.3, 0.9},
                                    {"dorsal.amplitude_rad", 0.3, 0.9}};
  std::vector<optimize::Objective> objectives{optimize::Objective::trusted_share,
                                              optimize::Objective::blur};
  std::vector<std::string> constraints;  // "trusted-share>=0.02"
  int population = 40;
  int generations = 49;
  long long seed = 1;
  optimize::BlurCamera camera;
};

}  // namespace gaittrust::gui
