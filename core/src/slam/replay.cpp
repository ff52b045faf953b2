#include <algorithm>
#include <gaittrust/slam/gating.hpp>
#include <gaittrust/slam/graph_algebra.hpp>
#include <gaittrust/slam/replay.hpp>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>

namespace gaittrust {

namespace {

// A graph's vertices in time order, with edges as index pairs.
ReplaySide side_of(const PoseGraph& g, const VertexStamps& stamps) {
  ReplaySide s;
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t i = 0; i < g.vertices.size(); ++i) {
    const long long id = g.vertices[i].id;
    order.emplace_back(stamps.empty() ? static_cast<double>(id) : stamps.at(id), i);
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::map<long long, std::size_t> index_of;
  for (const auto& [t, i] : order) {
    index_of[g.vertices[i].id] = s.poses.poses.size();
    s.poses.poses.push_back(stamped_pose(t, pose_of(g.vertices[i].estimate, g.dimension)));
    s.ids.push_back(g.vertices[i].id);
  }
  // Sequential here means between poses next to each other in time, so that a bridge over
  // dropped vertices (ids a -> b) is drawn and counted as the chain it replaces, not as a loop.
  for (const auto& e : g.edges) {
    const std::size_t a = index_of.at(e.from), b = index_of.at(e.to);
    s.edges.emplace_back(a, b);
    s.loop.push_back(b != a + 1);
  }
  return s;
}

ReplaySide side_of(const Trajectory& t, const std::vector<long long>& ids) {
  ReplaySide s;
  s.poses = t;
  s.ids = ids;
  for (std::size_t i = 0; i + 1 < t.poses.size(); ++i) {
    s.edges.emplace_back(i, i + 1);
    s.loop.push_back(false);
  }
  return s;
}

void measure(ReplaySide& s, const Trajectory* gt, double max_dt_s) {
  for (std::size_t i = 0; i + 1 < s.poses.poses.size(); ++i) {
    s.path_length_m += (s.poses.poses[i + 1].position - s.poses.poses[i].position).norm();
  }
  if (!gt) {
    return;
  }
  TrajectoryEvaluation e = evaluate_trajectory(s.poses, *gt, Alignment::se3, 1, max_dt_s);
  if (!e.ate) {
    return;  // fewer than 3 pairs: no alignment possible
  }
  s.ate = std::move(e.ate);
  s.rpe = e.rpe;
}

}  // namespace

namespace {

void fill_phase_and_trust(const Trajectory& t,
                          const std::function<std::optional<double>(double)>& phase_at,
                          const TrustTable& trust, std::vector<double>& phase,
                          std::vector<double>& g) {
  phase.assign(t.poses.size(), std::numeric_limits<double>::quiet_NaN());
  g.assign(t.poses.size(), 0.0);
  for (std::size_t i = 0; i < t.poses.size(); ++i) {
    if (const auto p = phase_at(t.poses[i].timestamp_s)) {
      phase[i] = *p;
      g[i] = std::max(0.0, trust.evaluate(*p));
    }
  }
}

void fill_phase_and_trust(Replay& r, const std::function<std::optional<double>(double)>& phase_at,
                          const TrustTable& trust) {
  fill_phase_and_trust(r.unfiltered.poses, phase_at, trust, r.phase, r.trust);
  fill_phase_and_trust(r.filtered.poses, phase_at, trust, r.filtered_phase, r.filtered_trust);
}

// The index among `all` (unique ids) of each of `kept`'s ids. The kept ids are usually in the
// same order as all of them (gating keeps the time order): one walk finds them; a map otherwise.
std::vector<std::size_t> kept_indices(const std::vector<long long>& all,
                                      const std::vector<long long>& kept) {
  std::vector<std::size_t> out;
  out.reserve(kept.size());
  std::size_t i = 0;
  for (long long id : kept) {
    while (i < all.size() && all[i] != id) {
      ++i;
    }
    if (i == all.size()) {
      break;
    }
    out.push_back(i++);
  }
  if (out.size() == kept.size()) {
    return out;
  }
  std::map<long long, std::size_t> index_of;
  for (std::size_t k = 0; k < all.size(); ++k) {
    index_of[all[k]] = k;
  }
  out.clear();
  for (long long id : kept) {
    out.push_back(index_of.at(id));
  }
  return out;
}

}  // namespace

Replay compare_runs(const Trajectory& unfiltered, const Trajectory& filtered,
                    const std::function<std::optional<double>(double)>& phase_at,
                    const TrustTable& trust, const Trajectory* gt, double max_dt_s) {
  Replay r;
  std::vector<long long> ids(unfiltered.poses.size());
  std::iota(ids.begin(), ids.end(), 0LL);
  r.unfiltered = side_of(unfiltered, ids);
  std::vector<long long> filtered_ids;
  for (const auto& p : filtered.poses) {
    const auto it =
        std::lower_bound(unfiltered.poses.begin(), unfiltered.poses.end(), p.timestamp_s,
                         [](const StampedPose& q, double t) { return q.timestamp_s < t; });
    const bool same = it != unfiltered.poses.end() && it->timestamp_s == p.timestamp_s;
    filtered_ids.push_back(same ? it - unfiltered.poses.begin() : -1);
  }
  r.filtered = side_of(filtered, filtered_ids);
  for (long long id : filtered_ids) {
    if (id >= 0) {
      r.kept.push_back(static_cast<std::size_t>(id));
    }
  }
  fill_phase_and_trust(r, phase_at, trust);
  r.dropped = unfiltered.poses.size() - r.kept.size();
  measure(r.unfiltered, gt, max_dt_s);
  measure(r.filtered, gt, max_dt_s);
  return r;
}

Replay run_replay(const ReplaySource& src,
                  const std::function<std::optional<double>(double)>& phase_at,
                  const TrustTable& trust, const Trajectory* gt, double max_dt_s,
                  const Replay* previous, TrustWeighting weighting) {
  if (src.trajectory.has_value() == src.graph.has_value()) {
    throw std::invalid_argument("run_replay: expected a trajectory or a graph");
  }
  Replay r;
  r.graph_input = src.graph.has_value();
  if (r.graph_input) {
    std::optional<PoseGraph> guessed;  // an edges-only graph gets its initial guess on a copy
    if (src.graph->vertices.empty()) {
      guessed = *src.graph;
      initial_guess_from_sequential_edges(*guessed);
    }
    const PoseGraph& g = guessed ? *guessed : *src.graph;
    if (!previous) {
      r.unfiltered = side_of(g, src.stamps);
    }
    GatedGraph gated = gate_graph(g, src.stamps, phase_at, trust, weighting);
    r.weighting = weighting;
    r.zero_weight_edges = gated.zero_weight_edges;
    r.filtered = side_of(gated.graph, src.stamps);
    r.filtered_graph = std::move(gated.graph);
    r.dropped = gated.dropped_vertices;
    r.outside_phase_log = gated.outside_phase_log;
    r.dropped_edges = gated.dropped_edges;
    r.scaled_edges = gated.scaled_edges;
    r.bridged_edges = gated.bridged_edges;
    r.unbridged_gaps = gated.unbridged_gaps;
    r.fix_moved = gated.fix_moved;
  } else {
    const Trajectory& t = *src.trajectory;
    std::vector<long long> ids(t.poses.size());
    std::iota(ids.begin(), ids.end(), 0LL);
    if (!previous) {
      r.unfiltered = side_of(t, ids);
    }
    const GatedTrajectory gated = gate_trajectory(t, phase_at, trust);
    r.dropped = gated.dropped;
    r.outside_phase_log = gated.outside_phase_log;
    std::vector<long long> kept_ids;
    std::size_t j = 0;  // the kept poses are a subsequence of the input
    for (std::size_t i = 0; i < t.poses.size() && j < gated.kept.poses.size(); ++i) {
      if (t.poses[i].timestamp_s == gated.kept.poses[j].timestamp_s) {
        kept_ids.push_back(static_cast<long long>(i));
        ++j;
      }
    }
    r.filtered = side_of(gated.kept, kept_ids);
  }
  if (previous) {
    r.unfiltered = previous->unfiltered;
  }
  r.kept = kept_indices(r.unfiltered.ids, r.filtered.ids);
  // Per input pose, for colouring; a filtered pose has its input pose's time, phase and trust.
  fill_phase_and_trust(r.unfiltered.poses, phase_at, trust, r.phase, r.trust);
  r.filtered_phase.clear();
  r.filtered_trust.clear();
  for (std::size_t i : r.kept) {
    r.filtered_phase.push_back(r.phase[i]);
    r.filtered_trust.push_back(r.trust[i]);
  }
  if (!previous) {
    measure(r.unfiltered, gt, max_dt_s);
  }
  measure(r.filtered, gt, max_dt_s);
  return r;
}

OptimizedReplaySide optimize_replay_side(PoseGraph graph, const VertexStamps& stamps,
                                         const Trajectory* gt, GraphOptimizerOptions options,
                                         double max_dt_s) {
  OptimizedReplaySide out;
  options.fix_each_part = true;
  out.result = optimize_graph(graph, options);
  out.side = side_of(graph, stamps);
  measure(out.side, gt, max_dt_s);
  out.graph = std::move(graph);
  return out;
}

void optimize_replay(Replay& r, const ReplaySource& src, const Trajectory* gt,
                     const GraphOptimizerOptions& options, double max_dt_s,
                     const Replay* previous) {
  if (!r.graph_input || !src.graph) {
    return;
  }
  if (previous && previous->unfiltered_optimized) {
    r.unfiltered_optimized = previous->unfiltered_optimized;
  } else {
    r.unfiltered_optimized = optimize_replay_side(*src.graph, src.stamps, gt, options, max_dt_s);
  }
  // The gated graph's lines are not the file's: its edges are named by index and ids.
  GraphOptimizerOptions gated = options;
  gated.source = options.source + " (gated)";
  gated.lines = nullptr;
  r.filtered_optimized = optimize_replay_side(r.filtered_graph, src.stamps, gt, gated, max_dt_s);
}

}  // namespace gaittrust
