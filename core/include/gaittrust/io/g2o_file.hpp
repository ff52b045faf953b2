#pragma once
// g2o files: read (InputError with file and line: token counts, NaN, zero quaternions, mixed 2D and
// 3D, duplicate vertices, an edge to a vertex the file does not define when it defines vertices)
// and write (shortest round-trip numbers, file order kept, other tags verbatim).
#include <gaittrust/slam/pose_graph.hpp>
#include <string>
#include <string_view>

namespace gaittrust::io {

PoseGraph parse_g2o(std::string_view text, const std::string& source);
PoseGraph read_g2o_file(const std::string& path);
std::string format_g2o(const PoseGraph& graph);

// Whether a text is a g2o graph (its first tag is VERTEX*, EDGE* or FIX) rather than a trajectory.
bool looks_like_g2o(std::string_view text);

}  // namespace gaittrust::io
