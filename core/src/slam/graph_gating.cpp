#include <algorithm>
#include <gaittrust/slam/graph_algebra.hpp>
#include <gaittrust/slam/graph_gating.hpp>
#include <optional>
#include <stdexcept>

namespace gaittrust {

namespace {

void scale_information(GraphEdge& e, double g) {
  for (double& x : e.information) {
    x = g == 0.0 ? 0.0 : x * g;  // no -0 in a written file
  }
}

}  // namespace

const char* trust_weighting_name(TrustWeighting weighting) {
  switch (weighting) {
    case TrustWeighting::drop:
      return "drop";
    case TrustWeighting::scale:
      return "scale";
    default:
      return "drop+scale";
  }
}

std::optional<TrustWeighting> trust_weighting_of(const std::string& name) {
  for (TrustWeighting w :
       {TrustWeighting::drop, TrustWeighting::scale, TrustWeighting::drop_and_scale}) {
    if (name == trust_weighting_name(w)) {
      return w;
    }
  }
  return std::nullopt;
}

namespace {

// Every vertex's G (0 when dropped, or outside the phase log); out.trust gets the kept ones.
std::map<long long, double> vertex_trust(
    const PoseGraph& in, const VertexStamps& stamps,
    const std::function<std::optional<double>(double)>& phase_at, const TrustTable& trust,
    bool drop, GatedGraph& out) {
  std::map<long long, double> g_of;
  for (const auto& v : in.vertices) {
    const double t = stamps.empty() ? static_cast<double>(v.id) : stamps.at(v.id);
    const auto phase = phase_at(t);
    double g = 0.0;
    if (!phase) {
      ++out.outside_phase_log;
    } else {
      g = trust.evaluate(*phase);
      if (g <= 0.0 && drop) {
        ++out.dropped_vertices;
      }
    }
    g_of[v.id] = std::max(g, 0.0);
    if (g > 0.0 || !drop) {
      out.trust[v.id] = std::max(g, 0.0);
    }
  }
  return g_of;
}

// Bridges: for consecutive kept ids a < b with a dropped vertex between them, the chain of the
// first sequential edge out of each id from a to b - 1; by the index of the chain's first edge.
std::map<std::size_t, GraphEdge> bridges(const PoseGraph& in,
                                         const std::map<long long, double>& g_of, bool scale,
                                         GatedGraph& out) {
  auto kept = [&](long long id) { return out.trust.count(id) != 0; };
  std::map<long long, std::size_t> sequential;  // from -> index of its first edge from -> from + 1
  for (std::size_t i = 0; i < in.edges.size(); ++i) {
    if (in.edges[i].to == in.edges[i].from + 1) {
      sequential.emplace(in.edges[i].from, i);
    }
  }
  std::map<std::size_t, GraphEdge> bridge_at;
  std::vector<long long> ids;
  for (const auto& [id, g] : g_of) {
    ids.push_back(id);
  }
  // Walk the ids in order; the ids between two kept ones are dropped ones (bounded by the vertex
  // count, however sparse the ids are).
  std::optional<std::size_t> last;  // index in ids of the last kept vertex
  for (std::size_t k = 0; k < ids.size(); ++k) {
    if (!kept(ids[k])) {
      continue;
    }
    if (last && k > *last + 1) {
      bool complete = true;
      for (std::size_t j = *last; j < k && complete; ++j) {
        complete = ids[j + 1] == ids[j] + 1 && sequential.count(ids[j]) != 0;
      }
      if (!complete) {
        ++out.unbridged_gaps;
      } else {
        GraphEdge bridge = in.edges[sequential.at(ids[*last])];
        for (std::size_t j = *last + 1; j < k; ++j) {
          bridge = compose_edges(bridge, in.edges[sequential.at(ids[j])], in.dimension);
        }
        const double w = std::min(g_of.at(ids[*last]), g_of.at(ids[k]));
        if (scale && w < 1.0) {
          scale_information(bridge, w);
          ++out.scaled_edges;
        }
        bridge_at.emplace(sequential.at(ids[*last]), std::move(bridge));
        ++out.bridged_edges;
      }
    }
    last = k;
  }
  return bridge_at;
}

// The gated graph in the input's line order: kept vertices, each bridge before the edge its
// chain starts with, kept edges (scaled), the FIX lines (moved to the first kept vertex when
// every fixed one is dropped), the other lines.
void write_gated_graph(const PoseGraph& in, const std::map<std::size_t, GraphEdge>& bridge_at,
                       bool scale, GatedGraph& out) {
  auto kept = [&](long long id) { return out.trust.count(id) != 0; };
  PoseGraph& g = out.graph;
  g.dimension = in.dimension;
  g.ignored_tags = in.ignored_tags;
  bool any_fix_kept = false, any_fix = !in.fixed.empty();
  for (long long id : in.fixed) {
    any_fix_kept = any_fix_kept || kept(id);
  }
  bool fix_placed = false;
  for (const auto& [kind, i] : in.order) {
    switch (kind) {
      case 'v':
        if (kept(in.vertices[i].id)) {
          g.order.emplace_back('v', g.vertices.size());
          g.vertices.push_back(in.vertices[i]);
        }
        break;
      case 'e': {
        const GraphEdge& e = in.edges[i];
        if (const auto b = bridge_at.find(i); b != bridge_at.end()) {
          g.order.emplace_back('e', g.edges.size());
          g.edges.push_back(b->second);
        }
        if (kept(e.from) && kept(e.to)) {
          GraphEdge copy = e;
          const double w = std::min(out.trust.at(e.from), out.trust.at(e.to));
          if (scale && w < 1.0) {
            scale_information(copy, w);
            ++out.scaled_edges;
            out.zero_weight_edges += w == 0.0 ? 1 : 0;
          }
          g.order.emplace_back('e', g.edges.size());
          g.edges.push_back(std::move(copy));
        } else {
          ++out.dropped_edges;
        }
        break;
      }
      case 'f':
        if (kept(in.fixed[i])) {
          g.order.emplace_back('f', g.fixed.size());
          g.fixed.push_back(in.fixed[i]);
        } else if (any_fix && !any_fix_kept && !fix_placed && !out.trust.empty()) {
          // Keep the gauge fixed: the first kept vertex takes the dropped anchor's place.
          g.order.emplace_back('f', g.fixed.size());
          g.fixed.push_back(out.trust.begin()->first);
          fix_placed = out.fix_moved = true;
        }
        break;
      default:
        g.order.emplace_back('o', g.other_lines.size());
        g.other_lines.push_back(in.other_lines[i]);
        break;
    }
  }
}

}  // namespace

GatedGraph gate_graph(const PoseGraph& in, const VertexStamps& stamps,
                      const std::function<std::optional<double>(double)>& phase_at,
                      const TrustTable& trust, TrustWeighting weighting) {
  const bool drop = weighting != TrustWeighting::scale;
  const bool scale = weighting != TrustWeighting::drop;
  if (in.vertices.empty() && !in.edges.empty()) {
    throw std::invalid_argument("gate_graph: the graph needs vertices (an initial guess) first");
  }
  GatedGraph out;
  const std::map<long long, double> g_of = vertex_trust(in, stamps, phase_at, trust, drop, out);
  write_gated_graph(in, bridges(in, g_of, scale, out), scale, out);
  return out;
}

}  // namespace gaittrust
