#include <gaittrust/error.hpp>
#include <gaittrust/io/atomic_file.hpp>
#include <gaittrust/io/number_format.hpp>
#include <gaittrust/io/simulation_report_file.hpp>
#include <limits>

#include "json_reader.hpp"
#include "metrics_json_tree.hpp"

namespace gaittrust::io {

namespace {

using nlohmann::ordered_json;

const char* direction_name(MotionDirection d) {
  return d == MotionDirection::forward ? "forward" : "sideways";
}

ordered_json run_json(const SimulationRunReport& r) {
  ordered_json j;
  j["frames_used"] = r.frames_used;
  j["tracking_failures"] = r.tracking_failures;
  j["failure_reasons"] = ordered_json::object();
  for (const auto& [reason, n] : r.failure_reasons) {
    j["failure_reasons"][reason] = n;
  }
  j["vertices"] = r.vertices;
  j["edges"] = r.edges;
  j["ate"] = r.ate ? detail::ate_json(*r.ate) : ordered_json(nullptr);
  j["rpe"] = r.rpe ? detail::rpe_json(*r.rpe) : ordered_json(nullptr);
  j["map_points"] = r.map_points;
  j["map_rms_m"] = r.map_rms_m ? ordered_json(*r.map_rms_m) : ordered_json(nullptr);
  return j;
}

long long count(detail::ObjectReader& o, const std::string& key) {
  const long long n = o.integer(key);
  if (n < 0) {
    o.fail(key, "expected a count (an integer >= 0), got " + std::to_string(n));
  }
  return n;
}

int int_in(detail::ObjectReader& o, const std::string& key, long long lo, long long hi,
           const nlohmann::json& v) {
  if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi) {
    o.fail(key, "expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi) +
                    ", got " + v.dump());
  }
  return static_cast<int>(v.get<long long>());
}

double number_in(detail::ObjectReader& o, const std::string& key, SettingRange range) {
  const double v = o.number(key);
  if (!range.contains(v)) {
    o.fail(key, "expected a number in [" + format_number(range.lo) + ", " +
                    format_number(range.hi) + "], got " + format_number(v));
  }
  return v;
}

// Counts the simulation cannot have written (more trusted frames than frames, a run fed other
// frames than its own) mean the report was edited or belongs elsewhere.
void require_at_most(detail::ObjectReader& o, const std::string& key, long long value,
                     const std::string& bound_key, long long bound) {
  if (value > bound) {
    o.fail(key, "expected at most " + bound_key + " (" + std::to_string(bound) + "), got " +
                    std::to_string(value));
  }
}

SimulationRunReport read_run(detail::ObjectReader o) {
  SimulationRunReport r;
  r.frames_used = count(o, "frames_used");
  r.tracking_failures = count(o, "tracking_failures");
  {
    const nlohmann::json& reasons = o.get("failure_reasons");
    detail::ObjectReader ro(reasons, o.source(), o.key_path("failure_reasons"));
    for (const auto& [reason, n] : reasons.items()) {
      r.failure_reasons[reason] = count(ro, reason);
    }
    ro.finish(nullptr);
  }
  r.vertices = count(o, "vertices");
  r.edges = count(o, "edges");
  require_at_most(o, "tracking_failures", r.tracking_failures, "frames_used", r.frames_used);
  if (r.vertices != r.frames_used - r.tracking_failures) {
    o.fail("vertices", "expected frames_used - tracking_failures (" +
                           std::to_string(r.frames_used - r.tracking_failures) +
                           ": one per tracked frame), got " + std::to_string(r.vertices));
  }
  if (!o.get("ate").is_null()) {
    auto a = o.object("ate");
    r.ate = detail::read_ate_json(a);
  }
  if (!o.get("rpe").is_null()) {
    auto a = o.object("rpe");
    r.rpe = detail::read_rpe_json(a);
  }
  r.map_points = count(o, "map_points");
  o.get("map_rms_m");  // required, a number or null
  r.map_rms_m = o.nullable_number("map_rms_m");
  o.finish(nullptr);
  return r;
}

}  // namespace

std::string format_simulation_report(const SimulationReport& s) {
  ordered_json report;
  report["format"] = kSimulationReportFormat;
  report["gait"] = s.gait;
  report["direction"] = direction_name(s.direction);
  report["speed_m_s"] = s.speed_m_s;
  report["duration_s"] = s.duration_s;
  report["fps"] = s.fps;
  report["seed"] = s.seed;
  report["size"] = {s.width, s.height};
  report["exposure_s"] = s.exposure_s;
  report["blur_subframes"] = s.blur_subframes;
  report["dwell_factor"] = s.dwell_factor;
  report["frames"] = s.frames;
  report["trusted_frames"] = s.trusted_frames;
  for (SimulationRun run : kSimulationRuns) {
    report[simulation_run_name(run)] = run_json(s.run(run));
  }
  return report.dump(2) + "\n";
}

SimulationReport parse_simulation_report(std::string_view text, const std::string& source) {
  const nlohmann::json doc = detail::parse_json(text, source);
  detail::ObjectReader o(doc, source, "");
  SimulationReport s;
  const std::string format = o.string("format");
  if (format != kSimulationReportFormat) {
    o.fail("format",
           "expected \"" + std::string(kSimulationReportFormat) + "\", got \"" + format + "\"");
  }
  s.gait = o.string("gait");
  const std::string direction = o.string("direction");
  if (direction != "forward" && direction != "sideways") {
    o.fail("direction", "expected \"forward\" or \"sideways\", got \"" + direction + "\"");
  }
  s.direction = direction == "forward" ? MotionDirection::forward : MotionDirection::sideways;
  s.speed_m_s = number_in(o, "speed_m_s", kSimulationSpeed_m_s);
  s.duration_s = number_in(o, "duration_s", kSimulationDuration_s);
  s.fps = number_in(o, "fps", kSimulationFps);
  const nlohmann::json& seed = o.get("seed");
  constexpr unsigned long long kMaxSeed = std::numeric_limits<unsigned>::max();
  if (!seed.is_number_unsigned() || seed.get<unsigned long long>() > kMaxSeed) {
    o.fail("seed",
           "expected an integer in 0.." + std::to_string(kMaxSeed) + ", got " + seed.dump());
  }
  s.seed = static_cast<unsigned>(seed.get<unsigned long long>());
  const nlohmann::json& size = o.get("size");
  if (!size.is_array() || size.size() != 2) {
    o.fail("size", "expected [width, height] in pixels, got " + size.dump());
  }
  s.width = int_in(o, "size", 1, 1 << 16, size[0]);
  s.height = int_in(o, "size", 1, 1 << 16, size[1]);
  s.exposure_s = number_in(o, "exposure_s", kSimulationExposure_s);
  s.blur_subframes = int_in(o, "blur_subframes", 1, 1 << 16, o.get("blur_subframes"));
  s.dwell_factor = number_in(o, "dwell_factor", kSimulationDwellFactor);
  s.frames = count(o, "frames");
  s.trusted_frames = count(o, "trusted_frames");
  require_at_most(o, "trusted_frames", s.trusted_frames, "frames", s.frames);
  for (SimulationRun run : kSimulationRuns) {
    const std::string name = simulation_run_name(run);
    s.run(run) = read_run(o.object(name));
    // The unfiltered run is fed every frame, the filtered one the trusted frames.
    const bool u = run == SimulationRun::unfiltered;
    const long long fed = u ? s.frames : s.trusted_frames;
    if (s.run(run).frames_used != fed) {
      o.fail(name + ".frames_used", std::string("expected ") + (u ? "frames" : "trusted_frames") +
                                        " (" + std::to_string(fed) + "), got " +
                                        std::to_string(s.run(run).frames_used));
    }
  }
  o.finish(nullptr);
  return s;
}

SimulationReport read_simulation_report(const std::string& path) {
  return parse_simulation_report(read_text_file(path), path);
}

}  // namespace gaittrust::io
