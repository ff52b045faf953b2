#pragma once
// Angular-speed samples that are artefacts of the virtual chassis, not motion (conventions.md
// section 17). Where the head's projection on the chassis' long axis crosses zero, the rule "x
// points toward the head" flips x (and z) between two samples: the frame turns by about 180 deg in
// one step, whatever the sampling, and that step's speed is S times a half turn per cycle (about
// 180 000 deg/s at 1000 samples and 1 cycle/s) while its neighbours turn at a few hundred. A step
// is flagged when it is both unresolvable (it turns more than kSpikeMinStepDeg between consecutive
// samples) and isolated (its speed is at least kSpikeLocalRatio times the median of the samples
// around it), so a fast but resolved stretch of the curve is never flagged.
#include <gaittrust/model/curve.hpp>
#include <vector>

namespace gaittrust {

// A quarter turn between consecutive samples: beyond it the axes' signs, not the motion, decide
// the step (a flip of x is a half turn less the motion).
inline constexpr double kSpikeMinStepDeg = 90.0;
// ... and five times the local (upper) median speed: a flip next to fast motion at coarse sampling
// (sidewind with a lateral slope of 0.1 rad/joint at 100 samples: 7 times) still counts.
inline constexpr double kSpikeLocalRatio = 5.0;

// The half-width of the local window: max(2, ceil(S / 100)) samples on each side (circular).
int spike_window_half_width(int samples);

// One flag per sample (1: its speed is an artefact); empty when the curve has no speed. Depends
// only on the speeds in rad per cycle: invariant under the gait's rate and the camera mount, and
// a circular shift of the samples shifts the flags with them.
std::vector<char> flag_speed_spikes(const DeviationCurve& curve);
// The same on bare speeds (any unit proportional to rad per cycle) of S = speeds.size() samples
// over one cycle.
std::vector<char> flag_speed_spikes(const std::vector<double>& speed_rad_cycle);

}  // namespace gaittrust
