#include <gaittrust/error.hpp>
#include <gaittrust/io/simulation_report_file.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <gaittrust/text/number_format.hpp>
#include <limits>

#include "metrics_json_tree.hpp"
#include "text/json_reader.hpp"

namespace gaittrust::io {

namespace {

using nlohmann::ordered_json;

const char* direction_name(MotionDirection d) {
  return d == MotionDirection::forward ? "forward" : "sideways";
}

template <class Run>
void write_measures(ordered_json& j, const Run& r) {
  j["ate"] = r.ate ? detail::ate_json(*r.ate) : ordered_json(nullptr);
  j["rpe"] = r.rpe ? detail::rpe_json(*r.rpe) : ordered_json(nullptr);
  j["map_points"] = r.map_points;
  j["map_rms_m"] = r.map_rms_m ? ordered_json(*r.map_rms_m) : ordered_json(nullptr);
}

ordered_json optimized_json(const SimulationOptimizedRun& o) {
  ordered_json j;
  j["chi2_initial"] = o.chi2_initial;
  j["chi2_final"] = o.chi2_final;
  j["iterations"] = o.iterations;
  j["converged"] = o.converged;
  j["robust"] = {{"kind", robust_kernel_name(o.robust)},
                 {"width", o.robust == RobustKernel::none ? ordered_json(nullptr)
                                                          : ordered_json(o.robust_width)}};
  j["outlier_edges"] = o.outlier_edges;
  write_measures(j, o);
  return j;
}

// Format 1 reports (odometry chains) are written back as they were read: without the keys of 2.
bool is_format_2(const SimulationReport& s) {
  return s.unfiltered.edges_by_kind || s.filtered.edges_by_kind || s.unfiltered.optimized ||
         s.filtered.optimized;
}

ordered_json run_json(const SimulationRunReport& r, bool format_2) {
  ordered_json j;
  j["frames_used"] = r.frames_used;
  j["tracking_failures"] = r.tracking_failures;
  j["failure_reasons"] = ordered_json::object();
  for (const auto& [reason, n] : r.failure_reasons) {
    j["failure_reasons"][reason] = n;
  }
  j["vertices"] = r.vertices;
  j["edges"] = r.edges;
  write_measures(j, r);
  if (format_2) {
    const SimulationEdgeKinds k = r.edges_by_kind.value_or(SimulationEdgeKinds{});
    j["edges_by_kind"] = {{"odometry", k.odometry},
                          {"recent_keyframe", k.recent_keyframe},
                          {"loop_closure", k.loop_closure}};
    j["optimized"] = r.optimized ? optimized_json(*r.optimized) : ordered_json(nullptr);
  }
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

// "ate", "rpe" (objects or null), "map_points", "map_rms_m" (a number or null): the measures of
// the odometry's run and of the optimised one.
template <class Run>
void read_measures(detail::ObjectReader& o, Run& r) {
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
}

double chi2_of(detail::ObjectReader& o, const std::string& key) {
  const double v = o.number(key);
  if (v < 0.0) {
    o.fail(key, "expected a chi2 (a number >= 0), got " + format_number(v));
  }
  return v;
}

SimulationOptimizedRun read_optimized(detail::ObjectReader o) {
  SimulationOptimizedRun r;
  r.chi2_initial = chi2_of(o, "chi2_initial");
  r.chi2_final = chi2_of(o, "chi2_final");
  const nlohmann::json& iterations = o.get("iterations");
  r.iterations = int_in(o, "iterations", 0, 1 << 30, iterations);
  const nlohmann::json& converged = o.get("converged");
  if (!converged.is_boolean()) {
    o.fail("converged", "expected true or false, got " + converged.dump());
  }
  r.converged = converged.get<bool>();
  {
    detail::ObjectReader k = o.object("robust");
    const std::string kind = k.string("kind");
    bool known = false;
    for (RobustKernel c : {RobustKernel::none, RobustKernel::huber, RobustKernel::cauchy}) {
      if (kind == robust_kernel_name(c)) {
        r.robust = c;
        known = true;
      }
    }
    if (!known) {
      k.fail("kind", "expected \"none\", \"huber\" or \"cauchy\", got \"" + kind + "\"");
    }
    k.get("width");  // required: null without a kernel, else a width > 0
    const std::optional<double> width = k.nullable_number("width");
    if (r.robust == RobustKernel::none ? width.has_value() : !(width && *width > 0.0)) {
      k.fail("width", r.robust == RobustKernel::none ? "expected null (no kernel)"
                                                     : "expected a number > 0");
    }
    r.robust_width = width.value_or(0.0);
    k.finish(nullptr);
  }
  r.outlier_edges = count(o, "outlier_edges");
  read_measures(o, r);
  o.finish(nullptr);
  return r;
}

SimulationRunReport read_run(detail::ObjectReader o, bool format_2) {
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
  read_measures(o, r);
  if (format_2) {
    detail::ObjectReader k = o.object("edges_by_kind");
    SimulationEdgeKinds kinds;
    kinds.odometry = count(k, "odometry");
    kinds.recent_keyframe = count(k, "recent_keyframe");
    kinds.loop_closure = count(k, "loop_closure");
    k.finish(nullptr);
    if (kinds.total() != r.edges) {
      o.fail("edges_by_kind", "expected kinds that add up to edges (" + std::to_string(r.edges) +
                                  "), got " + std::to_string(kinds.total()));
    }
    r.edges_by_kind = kinds;
    // A run with a graph has it optimised; one without has nothing to optimise.
    if (o.get("optimized").is_null()) {
      if (r.vertices > 0) {
        o.fail("optimized", "expected the optimised run (the run has " +
                                std::to_string(r.vertices) + " vertices), got null");
      }
    } else {
      if (r.vertices == 0) {
        o.fail("optimized", "expected null (the run has no vertices)");
      }
      r.optimized = read_optimized(o.object("optimized"));
    }
  }
  o.finish(nullptr);
  return r;
}

}  // namespace

std::string format_simulation_report(const SimulationReport& s) {
  ordered_json report;
  const bool format_2 = is_format_2(s);
  report["format"] = format_2 ? kSimulationReportFormat : kSimulationReportFormat1;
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
  if (s.motion == MotionKind::stride) {
    report["motion"] = "stride";
    report["stride_m"] = s.stride_m;
  } else if (s.motion == MotionKind::physics) {
    report["motion"] = "physics";
  }
  if (s.timing_cycle_time_s) {
    report["timing_cycle_time_s"] = *s.timing_cycle_time_s;
  }
  report["frames"] = s.frames;
  report["trusted_frames"] = s.trusted_frames;
  for (SimulationRun run : kSimulationRuns) {
    report[simulation_run_name(run)] = run_json(s.run(run), format_2);
  }
  return report.dump(2) + "\n";
}

SimulationReport parse_simulation_report(std::string_view text, const std::string& source) {
  const nlohmann::json doc = detail::parse_json(text, source);
  detail::ObjectReader o(doc, source, "");
  SimulationReport s;
  const std::string format = o.string("format");
  if (format != kSimulationReportFormat && format != kSimulationReportFormat1) {
    o.fail("format", "expected \"" + std::string(kSimulationReportFormat) + "\" (or \"" +
                         std::string(kSimulationReportFormat1) + "\"), got \"" + format + "\"");
  }
  const bool format_2 = format == kSimulationReportFormat;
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
  if (o.has("motion")) {
    const std::string motion = o.string("motion");
    if (motion != "stride" && motion != "physics") {
      o.fail("motion",
             "expected \"stride\" or \"physics\" (constant motion writes no key), got \"" + motion +
                 "\"");
    }
    s.motion = motion == "stride" ? MotionKind::stride : MotionKind::physics;
    if (s.motion == MotionKind::stride) {
      s.stride_m = number_in(o, "stride_m", kSimulationStride_m);
    }
  }
  if (o.has("timing_cycle_time_s")) {
    const double t = o.number("timing_cycle_time_s");
    if (!(t > 0.0)) {
      o.fail("timing_cycle_time_s", "expected a number > 0, got " + format_number(t));
    }
    s.timing_cycle_time_s = t;
  }
  s.frames = count(o, "frames");
  s.trusted_frames = count(o, "trusted_frames");
  require_at_most(o, "trusted_frames", s.trusted_frames, "frames", s.frames);
  for (SimulationRun run : kSimulationRuns) {
    const std::string name = simulation_run_name(run);
    s.run(run) = read_run(o.object(name), format_2);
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
