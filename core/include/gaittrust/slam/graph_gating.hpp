#pragma once
// Gating a pose graph by the trust function. Each vertex gets G at the gait phase of its time
// stamp. Vertices with G = 0 (or no known phase) are dropped with every edge that touches them; a
// run of dropped vertices between two kept ones a < b is bridged by the edge a -> b composed from
// the sequential edges a -> a+1 -> ... -> b (information from the composed covariance,
// graph_algebra.hpp). Every kept or bridged edge's information is multiplied by the smaller G of
// its two ends (the paper's eq. 3), so 0 < G < 1 weakens a constraint without removing it.
// TrustWeighting separates the two effects (docs/conventions.md, "Trust weighting"): `drop` drops
// and bridges without scaling; `scale` drops nothing and scales every edge by min G, so an edge at
// a G = 0 vertex keeps zero information (kept, but it constrains nothing); `drop_and_scale` both.
#include <functional>
#include <gaittrust/slam/pose_graph.hpp>
#include <gaittrust/slam/vertex_trajectory.hpp>
#include <gaittrust/trust/trust.hpp>
#include <map>
#include <optional>
#include <string>

namespace gaittrust {

enum class TrustWeighting { drop, scale, drop_and_scale };

// "drop", "scale", "drop+scale"; and back (nullopt for another name).
const char* trust_weighting_name(TrustWeighting weighting);
std::optional<TrustWeighting> trust_weighting_of(const std::string& name);

struct GatedGraph {
  PoseGraph graph;                    // file order kept; a bridge takes its first edge's place
  std::map<long long, double> trust;  // G of each kept vertex
  std::size_t dropped_vertices = 0;   // G = 0 (scale: none is dropped)
  std::size_t zero_weight_edges = 0;  // scale: kept with zero information (min G = 0)
  std::size_t outside_phase_log = 0;  // no phase at the vertex's time: dropped too (G = 0)
  std::size_t dropped_edges = 0;      // touching a dropped vertex
  std::size_t scaled_edges = 0;       // kept or bridged with min G < 1 (drop: none)
  std::size_t bridged_edges = 0;      // bridges added
  std::size_t unbridged_gaps = 0;     // dropped runs without a complete sequential chain
  bool fix_moved = false;             // every fixed vertex dropped: the first kept one is fixed
};

// The graph must have vertices (see initial_guess_from_sequential_edges); `stamps` gives every
// vertex's time (empty: the id is the time). A vertex without a stamp is std::out_of_range.
GatedGraph gate_graph(const PoseGraph& graph, const VertexStamps& stamps,
                      const std::function<std::optional<double>(double)>& phase_at,
                      const TrustTable& trust,
                      TrustWeighting weighting = TrustWeighting::drop_and_scale);

}  // namespace gaittrust
