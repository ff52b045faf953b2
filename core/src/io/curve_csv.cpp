#include <gaittrust/io/curve_csv.hpp>
#include <gaittrust/text/number_format.hpp>

namespace gaittrust::io {

namespace {

std::string format_rows(const DeviationCurve& curve, const std::vector<char>* spikes) {
  std::string out = spikes ? "phase,deviation_deg,angular_speed_deg_s,speed_spike\n"
                           : "phase,deviation_deg,angular_speed_deg_s\n";
  out.reserve(out.size() + static_cast<std::size_t>(curve.samples) * 64);
  for (int i = 0; i < curve.samples; ++i) {
    out += format_number(curve.phase(i));
    out += ',';
    out += format_number(curve.deviation_deg[i]);
    out += ',';
    out += format_number(curve.angular_speed_deg_s(i));
    if (spikes) {
      out += (*spikes)[static_cast<std::size_t>(i)] ? ",1" : ",0";
    }
    out += '\n';
  }
  return out;
}

}  // namespace

std::string format_curve_csv(const DeviationCurve& curve) {
  return format_rows(curve, nullptr);
}

std::string format_curve_csv(const DeviationCurve& curve, const std::vector<char>& spikes) {
  return format_rows(curve, &spikes);
}

std::string format_curve_csv_range(const DeviationCurve& curve, double phase_min,
                                   double phase_max) {
  // Rows cut from the whole file, so they stay whatever format_curve_csv writes.
  const std::string all = format_curve_csv(curve);
  std::size_t at = all.find('\n') + 1;
  std::string out = all.substr(0, at);
  const double eps = 1e-12;
  for (int i = 0; i < curve.samples && at < all.size(); ++i) {
    const std::size_t next = all.find('\n', at) + 1;
    const double p = curve.phase(i);
    if (p >= phase_min - eps && p <= phase_max + eps) {
      out.append(all, at, next - at);
    }
    at = next;
  }
  return out;
}

}  // namespace gaittrust::io
