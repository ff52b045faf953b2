#pragma once
// What `curve --joint-log` writes (formats.md "Joint-log curves"): the folded curve in the
// recorded-curve CSV (read by trust --curve and timing --curve unchanged), its comment line also
// naming the steady window and the period, and the per-row series.
#include <gaittrust/slam/joint_log_curve.hpp>
#include <string>

namespace gaittrust::io {

// `# gaittrust.curve/1 source=recording cycles_per_s=... sensor_axis=+z reference=+x
// recorded_cycles=... poses=... window_begin_s=... window_end_s=... period_s=...` and the bins:
// the camera's axis against the chassis' long axis, so the deviation is the head deviation.
std::string format_joint_log_curve_csv(const JointLogCurve& curve);

// `time_s,phase,deviation_deg,angular_speed_deg_s`, one row per log row (time as in the log; the
// phase is empty where a phase log does not reach).
std::string format_joint_log_series_csv(const JointLogCurve& curve);

}  // namespace gaittrust::io
