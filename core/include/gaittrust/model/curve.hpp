#pragma once
// The deviation curve over one gait cycle (conventions.md sections 5 and 6): head deviation and
// head angular speed at S samples phi_i = i / S. Computed by a vectorised kernel (samples
// innermost); the workspace makes repeated evaluation allocation-free for a fixed size.
#include <gaittrust/model/gait.hpp>
#include <memory>
#include <vector>

namespace gaittrust {

struct RobotChain;

struct DeviationCurve {
  int samples = 0;
  double temporal_freq_rad_s = 0.0;
  std::vector<double> deviation_deg;            // theta_head(phi_i)
  std::vector<double> angular_speed_rad_cycle;  // rotation between samples i and i+1, per cycle
  // The gait it samples (set by compute_curve with the angular speed; empty for a curve read
  // from a CSV), so a consumer that needs the speed between samples (the timing designer) can
  // evaluate the same gait more finely.
  std::shared_ptr<const Gait> gait;
  // The robot it was computed for (compute_curve with a RobotChain); null: the built-in chain.
  std::shared_ptr<const RobotChain> robot;

  double phase(int i) const { return static_cast<double>(i) / samples; }
  double angular_speed_deg_s(int i) const;
  double max_deviation_deg() const;
  double min_deviation_deg() const;
};

struct CurveMinimum {
  int sample = 0;      // the sample at the minimum
  double phase = 0.0;  // refined by a parabola through the sample and its neighbours
  double deviation_deg = 0.0;
};

// Local minima of the periodic deviation curve (a sample no higher than its neighbours and lower
// than at least one; on a plateau, its first sample). Empty when the curve is flat.
std::vector<CurveMinimum> local_minima(const DeviationCurve& curve);

class CurveWorkspace {
 public:
  CurveWorkspace();
  ~CurveWorkspace();
  CurveWorkspace(CurveWorkspace&&) noexcept;
  CurveWorkspace& operator=(CurveWorkspace&&) noexcept;
  struct Buffers;
  Buffers& buffers() { return *buffers_; }

 private:
  std::unique_ptr<Buffers> buffers_;
};

inline constexpr int kDefaultSamples = 1000;
inline constexpr int kMinSamples = 3;
inline constexpr int kMaxSamples = 1000000;

// What a curve evaluation computes: the sweep needs only the deviation, which skips the y axis
// and the angular speed (angular_speed_rad_cycle is then left empty).
enum class CurveParts { deviation_and_speed, deviation_only };

// The gait must be valid (validate()); samples in [kMinSamples, kMaxSamples].
void compute_curve(const Gait& gait, int samples, CurveWorkspace& workspace, DeviationCurve& out,
                   CurveParts parts = CurveParts::deviation_and_speed);
DeviationCurve compute_curve(const Gait& gait, int samples = kDefaultSamples);

}  // namespace gaittrust
