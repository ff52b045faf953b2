#include <gaittrust/io/curve_csv.hpp>
#include <gaittrust/io/number_format.hpp>

namespace gaittrust::io {

std::string format_curve_csv(const DeviationCurve& curve) {
  std::string out = "phase,deviation_deg,angular_speed_deg_s\n";
  out.reserve(out.size() + static_cast<std::size_t>(curve.samples) * 64);
  for (int i = 0; i < curve.samples; ++i) {
    out += format_number(curve.phase(i));
    out += ',';
    out += format_number(curve.deviation_deg[i]);
    out += ',';
    out += format_number(curve.angular_speed_deg_s(i));
    out += '\n';
  }
  return out;
}

}  // namespace gaittrust::io
