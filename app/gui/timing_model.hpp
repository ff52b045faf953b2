#pragma once
// What the Gait timing panel shows and exports, derived from the workbench's curve, trust table
// and timing settings: the timing table (the designer's warp, or the constant dwell factor as a
// table), its summary against the uniform gait, and the series the plots draw against time. It is
// recomputed only when the document's revision moved (gait, rule or settings), so a slider drag
// pays for one design per frame and a still frame for none.
#include <gaittrust/model/curve.hpp>
#include <gaittrust/timing/timing_design.hpp>
#include <gaittrust/timing/timing_settings.hpp>
#include <gaittrust/timing/timing_table.hpp>
#include <gaittrust/trust/trust.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gaittrust::gui {

struct TimingSummary {
  double base_cycles_per_s = 0.0;
  double limit_deg_s = 0.0;           // designed: the limit; dwell: the worst trusted speed
  double uniform_cycle_time_s = 0.0;  // the uniform gait at the base rate
  double trusted_time_s = 0.0;
  double trusted_frames_per_cycle = 0.0;
  double uniform_trusted_frames_per_cycle = 0.0;  // the uniform gait at the base rate
  double worst_blur_px = 0.0;                     // where trusted, with the timing
  double uniform_worst_blur_px = 0.0;             // ... uniform at the base rate
  bool identity = false;                          // designed: the gait already meets the limit
  // designed, with a robot joint speed limit: the servo-feasible warp (conventions.md 21).
  double joint_limit_rad_s = 0.0;             // 0: none (the robot has no limit)
  double highest_average_cycles_per_s = 0.0;  // ... the highest feasible average rate
};

// Samples uniform in time over one cycle, [0, cycle_time_s), for Plot::line.
struct TimingSeries {
  std::vector<double> phase;           // the timing's phase
  std::vector<double> speed_deg_s;     // the head's angular speed with the timing
  std::vector<double> unwarped_deg_s;  // ... at the same phase, were it run at the base rate
  std::vector<std::pair<double, double>> trusted_s;  // time ranges where G > 0
  // With a joint speed limit: the fastest joint's speed with the timing and at the base rate
  // uniformly (rad/s), and the time ranges where the warp is at the limit (within 0.1 %).
  std::vector<double> joint_speed_rad_s;
  std::vector<double> unwarped_joint_rad_s;
  std::vector<std::pair<double, double>> at_joint_limit_s;
};

class TimingModel {
 public:
  static constexpr int kPlotSamples = 480;

  // Recomputes when `revision` differs from the last call's, else returns at once.
  void update(long long revision, const std::string& gait_name, const DeviationCurve& curve,
              const TrustTable& trust, const TimingSettings& settings);
  // Recomputes now, whatever the revision (benchmarks; the first update).
  void compute(const std::string& gait_name, const DeviationCurve& curve, const TrustTable& trust,
               const TimingSettings& settings);

  // No table when the settings have none (no trusted phase, an average rate out of reach):
  // message() says why. With a table, message() may carry a note (the warp is the identity).
  const std::optional<TimingTable>& table() const { return table_; }
  const std::string& message() const { return message_; }
  const TimingSummary& summary() const { return summary_; }
  const TimingSeries& series() const { return series_; }
  long long revision() const { return revision_; }
  double compute_ms() const { return compute_ms_; }

 private:
  void design(const std::string& gait_name, const DeviationCurve& curve, const TrustTable& trust,
              const TimingSettings& s);
  void dwell(const std::string& gait_name, const DeviationCurve& curve, const TrustTable& trust,
             const TimingSettings& s);
  bool servo_design(const std::string& gait_name, const DeviationCurve& curve,
                    const TrustTable& trust, const TimingSettings& s, const TimingDesigner& head);
  void sample(const DeviationCurve& curve, const TrustTable& trust);
  void sample_joints(const Gait& gait);

  long long revision_ = -1;
  std::optional<TimingTable> table_;
  std::string message_;
  TimingSummary summary_;
  TimingSeries series_;
  double compute_ms_ = 0.0;
};

// The workbench's playback on a timing table: the phase `dt_s` seconds of the table's clock later.
double advance_on_timing(const TimingTable& table, double phase, double dt_s);

}  // namespace gaittrust::gui
