#pragma once
// The timing designer (the paper's section VI made exact): slow the gait's phase where the camera
// is trusted, just enough that the head turns no faster than a limit there, and run the rest of
// the cycle at a base rate.
//
// The curve gives the head's rotation per cycle over each sample step, w_i (sample i to i + 1),
// so at a phase rate of r cycles/s the head turns at w_i * r. Sample i is trusted when
// G(i / S) > 0. Two rules bound the rate, and the slower one holds:
// - the sample rule, at the samples: where sample i is trusted, the first piece of its step at
//   min(C, V / w_i); when sample i + 1 is trusted, the step's last hundredth (a lead-in) at
//   min(C, V / w_{i+1}); so the limit holds at every trusted sample read from the knot segment
//   on either side (as a reader of the curve's own samples sees it);
// - the fine rule, wherever G > 0 (also between two untrusted samples: a window table's ends,
//   an interval narrower than a step): the cycle cut into at least 4096 sub-steps (k per sample
//   step), the curve's gait evaluated at them (curve.gait; a curve without one, read from a CSV,
//   has only its own steps, k = 1), and each trusted part of sub-step j at
//   min(C, V / max(u_{j-1}, u_j, u_{j+1})), u the sub-steps' rotation per cycle (k = 1: V / u_j).
//   So the speed sampled at any phase with G > 0, at any resolution, stays within the limit (up to
//   how much the speed changes within a sub-step's neighbourhood).
// Where G > 0 the curve's own step speed w_i holds too (min(C, V / w_i) on every trusted piece
// of step i), so a reader of the curve's steps anywhere in a step finds the limit met.
// The least possible cycle (each trusted phase at its own limit) is exceeded by the neighbour
// maximum, the lead-ins (a hundredth of a step each), the first piece after a trusted sample
// and keeping the step speeds: under 2 % from 37 samples up, up to 4.2 % at 24 (measured in
// test_timing_fine_limit.cpp). V is kept with a margin of one part in a million so another
// implementation of the curve, rounding differently, still finds it met.
#include <gaittrust/model/curve.hpp>
#include <gaittrust/timing/timing_table.hpp>
#include <gaittrust/trust/trust.hpp>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace gaittrust {

inline constexpr double kDefaultExposureS = 1.0 / 60.0;  // the simulated Kinect
inline constexpr double kDefaultFocalPx = 609.0;
inline constexpr double kDefaultCameraFps = 30.0;

// The head speed at which blur_px of motion blur builds up in one exposure: B / (FX * E) rad/s,
// in deg/s (small angles: a pixel at the image centre moves FX px per rad).
double blur_limit_deg_s(double blur_px, double exposure_s, double focal_px);
// The blur in px of a head turning at speed_deg_s during one exposure.
double blur_px(double speed_deg_s, double exposure_s, double focal_px);

// A stretch [begin, end) of the cycle's phase with the fastest phase rate the limit allows on it.
struct TimingPiece {
  double begin = 0.0;
  double end = 0.0;
  double max_rate_cycles_per_s = std::numeric_limits<double>::infinity();  // inf: not limited
  bool trusted = false;          // G > 0 on it (the pieces end at the trust table's boundaries)
  double speed_deg_cycle = 0.0;  // the head's turn per cycle on it (the fine speed model)
};

class TimingDesigner {
 public:
  // max_speed_deg_s: finite, > 0. Throws InputError (source "timing") when it is not, or when G
  // is 0 everywhere (no sample trusted and no interval between the samples).
  TimingDesigner(const DeviationCurve& curve, const TrustTable& trust, double max_speed_deg_s);

  double max_speed_deg_s() const { return max_speed_deg_s_; }
  // The cycle as pieces, in phase order, covering [0, 1).
  const std::vector<TimingPiece>& pieces() const { return pieces_; }

  // One warped cycle at base rate C (finite, > 0), and the part of it spent where G > 0.
  double cycle_time_s(double base_cycles_per_s) const;
  double trusted_time_s(double base_cycles_per_s) const;
  // The limit already holds at the base rate: the warp is the identity.
  bool is_identity(double base_cycles_per_s) const;
  // The shortest cycle any base rate reaches (C -> infinity): the limited pieces at their limit.
  double min_cycle_time_s() const;
  // The base rate whose warped cycle lasts cycle_time_s (exact: T(C) is piecewise of the form
  // a + b / C); none when cycle_time_s <= min_cycle_time_s() (or not finite, not > 0).
  std::optional<double> base_rate_for_cycle_time(double cycle_time_s) const;

  // The warp at base rate C as a table: one knot wherever the rate changes.
  TimingTable design(double base_cycles_per_s, const std::string& gait,
                     const std::string& sensor) const;

  // The fastest the head turns where G > 0, at the base rate uniformly or warped (deg/s): at each
  // trusted sample (the rate on either side of it) and on each trusted piece (its fine speed).
  double peak_trusted_speed_deg_s(double base_cycles_per_s, bool warped) const;

 private:
  double max_speed_deg_s_;
  std::vector<TimingPiece> pieces_;
  std::vector<std::size_t> cell_first_piece_;  // pieces of sample step i: [first[i], first[i+1])
  std::vector<double> speed_deg_cycle_;        // w_i
  std::vector<bool> trusted_sample_;
};

}  // namespace gaittrust
