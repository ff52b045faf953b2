#pragma once
// Vertex time stamps for a pose graph (formats.md): `id timestamp_s` rows (comma or white space,
// an optional header line, `#` comments), or a TUM trajectory whose k-th row is the time of the
// k-th vertex in id order. Errors name the file and line.
#include <gaittrust/pose_graph.hpp>
#include <gaittrust/trajectory.hpp>
#include <map>
#include <string>
#include <string_view>

namespace gaittrust::io {

using VertexStamps = std::map<long long, double>;

// ids_in_order: the graph's vertex ids, ascending (needed for the TUM form).
VertexStamps parse_vertex_stamps(std::string_view text, const std::string& source,
                                 const std::vector<long long>& ids_in_order);
VertexStamps read_vertex_stamps(const std::string& path,
                                const std::vector<long long>& ids_in_order);

// Whether a text is a g2o graph (its first tag is VERTEX*, EDGE* or FIX) rather than a trajectory.
bool looks_like_g2o(std::string_view text);

}  // namespace gaittrust::io

namespace gaittrust {

// The graph's vertices as a trajectory ordered by time: each vertex at its stamp, or at its id
// when `stamps` is empty. A vertex without a stamp (stamps not empty) is std::out_of_range.
Trajectory vertex_trajectory(const PoseGraph& graph, const io::VertexStamps& stamps);

}  // namespace gaittrust
