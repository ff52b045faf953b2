#pragma once
// Vertex time stamps for a pose graph (formats.md): `id timestamp_s` rows (comma or white space,
// an optional header line, `#` comments), or a TUM trajectory whose k-th row is the time of the
// k-th vertex in id order. Errors name the file and line.
#include <gaittrust/slam/vertex_trajectory.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace gaittrust::io {

using VertexStamps = gaittrust::VertexStamps;

// ids_in_order: the graph's vertex ids, ascending (needed for the TUM form; an `id` row must name
// one of them).
// other_ids: an `id` row may name a vertex the graph lacks (a whole run's stamps for a gated
// graph, `graph convert`); by default it is an error (`replay`: the stamps of that graph).
VertexStamps parse_vertex_stamps(std::string_view text, const std::string& source,
                                 const std::vector<long long>& ids_in_order,
                                 bool other_ids = false);
VertexStamps read_vertex_stamps(const std::string& path, const std::vector<long long>& ids_in_order,
                                bool other_ids = false);

}  // namespace gaittrust::io
