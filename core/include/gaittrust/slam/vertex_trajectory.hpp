#pragma once
// A pose graph's vertices read as a trajectory, by their time stamps (io/vertex_stamps.hpp reads
// them).
#include <gaittrust/slam/pose_graph.hpp>
#include <gaittrust/slam/trajectory.hpp>
#include <map>

namespace gaittrust {

// Vertex id -> time stamp in seconds.
using VertexStamps = std::map<long long, double>;

// The graph's vertices as a trajectory ordered by time: each vertex at its stamp, or at its id
// when `stamps` is empty. A vertex without a stamp (stamps not empty) is std::out_of_range.
Trajectory vertex_trajectory(const PoseGraph& graph, const VertexStamps& stamps);

}  // namespace gaittrust
