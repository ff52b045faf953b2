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
VertexStamps parse_vertex_stamps(std::string_view text, const std::string& source,
                                 const std::vector<long long>& ids_in_order);
VertexStamps read_vertex_stamps(const std::string& path,
                                const std::vector<long long>& ids_in_order);

}  // namespace gaittrust::io
