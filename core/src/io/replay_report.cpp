#include <gaittrust/io/optimization_json.hpp>
#include <gaittrust/io/replay_report.hpp>

#include "metrics_json_tree.hpp"

namespace gaittrust::io {

namespace {

nlohmann::ordered_json counts(const ReplaySide& s) {
  return {{"vertices", s.poses.poses.size()}, {"edges", s.edges.size()}};
}

// Fewer than 3 associated poses: no alignment possible, null.
nlohmann::ordered_json ate_of(const ReplaySide& s) {
  return s.ate ? detail::ate_json(s.ate->summary) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json rpe_of(const ReplaySide& s) {
  return s.rpe ? detail::rpe_json(*s.rpe) : nlohmann::ordered_json(nullptr);
}

// One optimised side: the parts it was held in, the object `graph optimize --report` writes, and
// with ground truth the ATE and RPE of the optimised vertices.
nlohmann::ordered_json optimized_json(const OptimizedReplaySide& o, bool with_groundtruth) {
  nlohmann::ordered_json j;
  j["parts"] = o.result.parts;
  j["optimization"] = nlohmann::ordered_json::parse(format_optimization_json(o.result));
  if (with_groundtruth) {
    j["ate"] = ate_of(o.side);
    j["rpe"] = rpe_of(o.side);
  }
  return j;
}

}  // namespace

std::string format_replay_report(const Replay& r, bool with_groundtruth) {
  nlohmann::ordered_json report;
  report["input"] = r.graph_input ? "g2o" : "tum";
  report["before"] = counts(r.unfiltered);
  report["after"] = counts(r.filtered);
  report["dropped"] = r.dropped;
  report["outside_phase_log"] = r.outside_phase_log;
  const bool optimized = r.unfiltered_optimized && r.filtered_optimized;
  // The default weighting without optimisation: the report as it was before either existed.
  const bool new_keys = optimized || r.weighting != TrustWeighting::drop_and_scale;
  if (r.graph_input) {
    report["edges"] = {{"dropped", r.dropped_edges},
                       {"scaled", r.scaled_edges},
                       {"bridged", r.bridged_edges},
                       {"unbridged_gaps", r.unbridged_gaps}};
    if (new_keys) {
      report["edges"]["zero_weight"] = r.zero_weight_edges;
    }
    report["fix_moved"] = r.fix_moved;
    if (new_keys) {
      report["weighting"] = trust_weighting_name(r.weighting);
    }
  }
  if (with_groundtruth) {
    // The vertices as read and as gated, before any optimisation.
    for (const auto& [name, side] :
         {std::pair<const char*, const ReplaySide*>{"unfiltered", &r.unfiltered},
          {"filtered", &r.filtered}}) {
      report["ate"][name] = ate_of(*side);
      report["rpe"][name] = rpe_of(*side);
    }
  }
  if (optimized) {
    report["optimized"] = {
        {"unfiltered", optimized_json(*r.unfiltered_optimized, with_groundtruth)},
        {"filtered", optimized_json(*r.filtered_optimized, with_groundtruth)}};
  }
  return report.dump(2) + "\n";
}

}  // namespace gaittrust::io
