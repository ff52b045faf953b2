#pragma once
// A replay: one trajectory or pose graph, gated by the trust function, with what a review needs of
// both sides (the unfiltered input and the filtered result): poses in time order, edges, path
// length, and with ground truth the ATE (SE(3) alignment, per-pose errors) and the RPE (K = 1).
// The command line's `replay` and the workbench's replay panel both use it.
#include <functional>
#include <gaittrust/slam/graph_gating.hpp>
#include <gaittrust/slam/graph_optimizer.hpp>
#include <gaittrust/slam/metrics.hpp>
#include <gaittrust/slam/pose_graph.hpp>
#include <gaittrust/slam/trajectory.hpp>
#include <gaittrust/trust/trust.hpp>
#include <optional>
#include <vector>

namespace gaittrust {

struct ReplaySide {
  Trajectory poses;                                        // time order
  std::vector<long long> ids;                              // vertex id (trajectory: row index)
  std::vector<std::pair<std::size_t, std::size_t>> edges;  // indices into poses
  std::vector<bool> loop;                                  // per edge: not id i -> i + 1
  double path_length_m = 0.0;                              // through the poses in time order
  std::optional<AteDetail> ate;                            // with ground truth and >= 3 pairs
  std::optional<RpeResult> rpe;
};

// One side's graph optimised: the optimiser's result (result.parts: the parts held apart, each
// at its own first vertex), the optimised graph, and its vertices in time order with the same
// edges and the metrics of a ReplaySide.
struct OptimizedReplaySide {
  GraphOptimizationResult result;
  PoseGraph graph;
  ReplaySide side;
};

struct ReplaySource {
  std::optional<Trajectory> trajectory;  // a TUM trajectory, or
  std::optional<PoseGraph> graph;        // a g2o graph (an edges-only graph gets its initial guess)
  VertexStamps stamps;               // the graph's vertex times (empty: the id is the time)
};

struct Replay {
  bool graph_input = false;
  ReplaySide unfiltered, filtered;
  PoseGraph filtered_graph;       // graph input only
  std::vector<double> phase;      // per unfiltered pose; NaN where unknown
  std::vector<double> trust;      // per unfiltered pose; 0 where dropped
  std::vector<std::size_t> kept;  // per filtered pose: its index among the unfiltered
  std::vector<double> filtered_phase, filtered_trust;  // per filtered pose, as phase and trust
  std::size_t dropped = 0, outside_phase_log = 0;
  std::size_t dropped_edges = 0, scaled_edges = 0, bridged_edges = 0, unbridged_gaps = 0;
  std::size_t zero_weight_edges = 0;  // weighting scale: edges at a G = 0 vertex
  bool fix_moved = false;
  TrustWeighting weighting = TrustWeighting::drop_and_scale;  // graph input
  // Graph input, after optimize_replay: each side's graph optimised.
  std::optional<OptimizedReplaySide> unfiltered_optimized, filtered_optimized;
};

// Throws std::invalid_argument when the source holds neither or both, and std::out_of_range when
// a graph vertex has no stamp. `previous`: an earlier replay of the same source and ground truth
// (only the trust or phase changed); its unfiltered side, which does not depend on them, is
// reused instead of measured again (the workbench re-gates on every edit of the rule).
Replay run_replay(const ReplaySource& source,
                  const std::function<std::optional<double>(double)>& phase_at,
                  const TrustTable& trust, const Trajectory* groundtruth, double max_dt_s = 0.02,
                  const Replay* previous = nullptr,
                  TrustWeighting weighting = TrustWeighting::drop_and_scale);

// Optimises a side's graph (optimize_graph with options.fix_each_part set, so that a graph in
// several parts is optimised part by part) and measures its vertices as run_replay measures a
// side. Throws what optimize_graph throws.
OptimizedReplaySide optimize_replay_side(PoseGraph graph, const VertexStamps& stamps,
                                         const Trajectory* groundtruth,
                                         GraphOptimizerOptions options, double max_dt_s = 0.02);

// Both sides of a graph replay optimised (a trajectory replay is left as it is): the source's
// graph as it is (options.source and options.lines name its file for errors) and the gated
// graph. `previous`: a replay of the same source whose unfiltered optimisation is reused (it does
// not depend on the trust).
void optimize_replay(Replay& replay, const ReplaySource& source, const Trajectory* groundtruth,
                     const GraphOptimizerOptions& options, double max_dt_s = 0.02,
                     const Replay* previous = nullptr);

// Two runs of the same frames compared (a simulation folder: `unfiltered` fed every frame to the
// odometry, `filtered` only the trusted ones): each side as it is, edges between consecutive
// poses, phase and trust per unfiltered pose, `kept` by equal time stamps, metrics as above.
Replay compare_runs(const Trajectory& unfiltered, const Trajectory& filtered,
                    const std::function<std::optional<double>(double)>& phase_at,
                    const TrustTable& trust, const Trajectory* groundtruth, double max_dt_s = 0.02);

}  // namespace gaittrust
