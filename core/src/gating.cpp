#include <algorithm>
#include <charconv>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/gating.hpp>
#include <gaittrust/io/atomic_file.hpp>
#include <numbers>

#include "io/text_lines.hpp"

namespace gaittrust {

std::optional<double> PhaseLog::phase_at(double t) const {
  if (timestamp_s.empty() || t < timestamp_s.front() || t > timestamp_s.back()) {
    return std::nullopt;
  }
  const auto it = std::upper_bound(timestamp_s.begin(), timestamp_s.end(), t);
  if (it == timestamp_s.end()) {
    return wrap_phase(unwrapped_phase.back());
  }
  const auto i = static_cast<std::size_t>(it - timestamp_s.begin());
  const double f = (t - timestamp_s[i - 1]) / (timestamp_s[i] - timestamp_s[i - 1]);
  return wrap_phase(unwrapped_phase[i - 1] + f * (unwrapped_phase[i] - unwrapped_phase[i - 1]));
}

PhaseLog parse_phase_log(std::string_view text, const std::string& source) {
  PhaseLog log;
  std::size_t line_no = 0, last_line = 1;
  bool header = false;
  io::detail::TextLines lines(text);
  std::string_view line;
  while (lines.next(line, line_no)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) {
      line.remove_suffix(1);
    }
    if (line.empty() || line[0] == '#') {
      continue;
    }
    last_line = line_no;
    const std::string where = "line " + std::to_string(line_no);
    if (!header) {
      if (line != "timestamp_s,phase") {
        throw InputError(source, where, "expected the header 'timestamp_s,phase'");
      }
      header = true;
      continue;
    }
    const auto comma = line.find(',');
    double t = 0, p = 0;
    auto num = [&](std::string_view s, double& v) {
      const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
      return ec == std::errc() && ptr == s.data() + s.size() && std::isfinite(v);
    };
    if (comma == std::string_view::npos || !num(line.substr(0, comma), t) ||
        !num(line.substr(comma + 1), p)) {
      throw InputError(source, where, "expected 'timestamp_s,phase' with two finite numbers");
    }
    if (p < 0.0 || p >= 1.0) {
      throw InputError(source, where, "expected a phase in [0, 1)");
    }
    if (!log.timestamp_s.empty() && t <= log.timestamp_s.back()) {
      throw InputError(source, where, "expected strictly increasing time stamps");
    }
    double u = p;
    if (!log.unwrapped_phase.empty()) {
      const double prev = log.unwrapped_phase.back();
      double step = p - wrap_phase(prev);
      if (step > 0.5) {
        step -= 1.0;
      }
      if (step <= -0.5) {
        step += 1.0;
      }
      u = prev + step;
    }
    log.timestamp_s.push_back(t);
    log.unwrapped_phase.push_back(u);
  }
  if (!header) {
    throw InputError(source, "line 1", "expected the header 'timestamp_s,phase'");
  }
  if (log.timestamp_s.size() < 2) {
    throw InputError(source, "line " + std::to_string(last_line), "expected at least two rows");
  }
  return log;
}

PhaseLog read_phase_log(const std::string& path) {
  return parse_phase_log(io::read_text_file(path), path);
}

std::function<std::optional<double>(double)> gait_phase_source(double temporal_freq_rad_s,
                                                               double t0_s) {
  return [=](double t) -> std::optional<double> {
    return wrap_phase((t - t0_s) * temporal_freq_rad_s / (2.0 * std::numbers::pi));
  };
}

GatedTrajectory gate_trajectory(const Trajectory& trajectory,
                                const std::function<std::optional<double>(double)>& phase_at,
                                const TrustTable& trust) {
  GatedTrajectory out;
  out.kept.stamped = trajectory.stamped;
  for (const auto& p : trajectory.poses) {
    const auto phase = phase_at(p.timestamp_s);
    if (!phase) {
      ++out.outside_phase_log;
      continue;
    }
    const double g = trust.evaluate(*phase);
    if (g <= 0.0) {
      ++out.dropped;
      continue;
    }
    out.kept.poses.push_back(p);
    out.trust.push_back(g);
  }
  return out;
}

}  // namespace gaittrust
