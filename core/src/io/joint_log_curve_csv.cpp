#include <cmath>
#include <gaittrust/io/joint_log_curve_csv.hpp>
#include <gaittrust/io/recorded_curve_csv.hpp>
#include <gaittrust/text/number_format.hpp>

#include "text/key_value_line.hpp"

namespace gaittrust::io {

std::string format_joint_log_curve_csv(const JointLogCurve& curve) {
  std::string out = format_recorded_curve_csv(curve.curve, "+z", "+x");
  const std::string window = detail::key_value_item("window_begin_s", curve.window_begin_s) +
                             detail::key_value_item("window_end_s", curve.window_end_s) +
                             detail::key_value_item("period_s", curve.period_s);
  out.insert(out.find('\n'), window);
  return out;
}

std::string format_joint_log_series_csv(const JointLogCurve& curve) {
  std::string out = "time_s,phase,deviation_deg,angular_speed_deg_s\n";
  for (const JointLogSeriesRow& r : curve.series) {
    out += format_number(r.time_s) + ',' + (std::isnan(r.phase) ? "" : format_number(r.phase)) +
           ',' + format_number(r.deviation_deg) + ',' + format_number(r.angular_speed_deg_s) + '\n';
  }
  return out;
}

}  // namespace gaittrust::io
