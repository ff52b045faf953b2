#include <gaittrust/io/replay_report.hpp>

#include "metrics_json_tree.hpp"

namespace gaittrust::io {

namespace {

nlohmann::ordered_json counts(const ReplaySide& s) {
  return {{"vertices", s.poses.poses.size()}, {"edges", s.edges.size()}};
}

}  // namespace

std::string format_replay_report(const Replay& r, bool with_groundtruth) {
  nlohmann::ordered_json report;
  report["input"] = r.graph_input ? "g2o" : "tum";
  report["before"] = counts(r.unfiltered);
  report["after"] = counts(r.filtered);
  report["dropped"] = r.dropped;
  report["outside_phase_log"] = r.outside_phase_log;
  if (r.graph_input) {
    report["edges"] = {{"dropped", r.dropped_edges},
                       {"scaled", r.scaled_edges},
                       {"bridged", r.bridged_edges},
                       {"unbridged_gaps", r.unbridged_gaps}};
    report["fix_moved"] = r.fix_moved;
  }
  if (with_groundtruth) {
    for (const auto& [name, side] :
         {std::pair<const char*, const ReplaySide*>{"unfiltered", &r.unfiltered},
          {"filtered", &r.filtered}}) {
      // Fewer than 3 associated poses: no alignment possible, null.
      report["ate"][name] =
          side->ate ? detail::ate_json(side->ate->summary) : nlohmann::ordered_json(nullptr);
      report["rpe"][name] =
          side->rpe ? detail::rpe_json(*side->rpe) : nlohmann::ordered_json(nullptr);
    }
  }
  return report.dump(2) + "\n";
}

}  // namespace gaittrust::io
