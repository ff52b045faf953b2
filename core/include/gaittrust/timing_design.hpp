#pragma once
// The timing designer (the paper's section VI made exact): slow the gait's phase where the camera
// is trusted, just enough that the head turns no faster than a limit there, and run the rest of
// the cycle at a base rate.
//
// The curve gives the head's rotation per cycle over each sample step, w_i (sample i to i + 1),
// so at a phase rate of r cycles/s the head turns at w_i * r. Sample i is trusted when
// G(i / S) > 0. The designer's rule, per sample step [i / S, (i + 1) / S]:
// - it runs at min(C, V / w_i) when sample i is trusted, else at the base rate C;
// - when sample i + 1 is trusted and must run slower than that, the step's last hundredth (a
//   lead-in) runs at min(C, V / w_{i+1}), so the rate is already limited just before it.
// So the limit holds at every trusted sample however the rate there is read: the knot segment on
// either side, or the average over the sample's step. The least possible cycle (each trusted
// step at its own limit) is beaten by nobody and exceeded only by the lead-ins, at most a
// hundredth of a step each (under 1 %). V is kept with a margin of one part in a million so
// another implementation of the curve, rounding differently, still finds it met. Phases with
// G > 0 between two untrusted samples (a window table's ends between samples) are not slowed:
// the curve says nothing about them beyond their samples.
#include <gaittrust/curve.hpp>
#include <gaittrust/timing_table.hpp>
#include <gaittrust/trust.hpp>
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
  bool trusted = false;  // G > 0 on it (the pieces end at the trust table's boundaries)
};

class TimingDesigner {
 public:
  // max_speed_deg_s: finite, > 0. Throws InputError (source "timing") when it is not, or when no
  // sample of the curve is trusted.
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

  // The fastest the head turns at a trusted sample, at the base rate uniformly or warped (on
  // either side of the sample, deg/s).
  double peak_trusted_speed_deg_s(double base_cycles_per_s, bool warped) const;

 private:
  double max_speed_deg_s_;
  std::vector<TimingPiece> pieces_;
  std::vector<std::size_t> cell_first_piece_;  // pieces of sample step i: [first[i], first[i+1])
  std::vector<double> speed_deg_cycle_;        // w_i
  std::vector<bool> trusted_sample_;
};

}  // namespace gaittrust
