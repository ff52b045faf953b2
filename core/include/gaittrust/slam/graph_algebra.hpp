#pragma once
// Pose-graph algebra: g2o vertices and edges as rigid motions, edges composed with first-order
// covariance propagation, and the initial guess of a graph that has only edges.
//
// Conventions (docs/conventions.md, "Pose graphs"): a g2o edge i -> j measures Z = X_i^-1 X_j.
// Its information matrix is over g2o's error vector: 3D [dx dy dz qx qy qz] of
// Z^-1 X_i^-1 X_j (the quaternion's vector part, about half the rotation angle), 2D [dx dy dth].
// Covariances are composed in the tangent space of right perturbations, X = Z exp(xi) with
// xi = [rho; phi] (rotation vector phi = 2 q_vec): Z_ab = Z_a Z_b and
// Sigma_ab = Ad(Z_b^-1) Sigma_a Ad(Z_b^-1)^T + Sigma_b.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <gaittrust/slam/pose_graph.hpp>

namespace gaittrust {

// A g2o estimate or measurement (7 numbers in 3D, 3 in 2D, where z = 0 and the rotation is about
// z) as a rigid motion, and back.
Eigen::Isometry3d pose_of(const std::vector<double>& g2o_pose, int dimension);
std::vector<double> g2o_pose_of(const Eigen::Isometry3d& pose, int dimension);

// The information matrix of an edge (6x6 in 3D, 3x3 in 2D, in g2o's error coordinates) from its
// upper triangle, and back.
Eigen::MatrixXd information_of(const GraphEdge& edge, int dimension);
std::vector<double> upper_triangle_of(const Eigen::MatrixXd& information);

// An information matrix is refused as indefinite (graph_optimizer.cpp) when an eigenvalue lies
// below -kIndefiniteInformationTolerance times its eigenvalue largest in magnitude; less is
// rounding.
inline constexpr double kIndefiniteInformationTolerance = 1e-9;

// Some published graphs (SE-Sync's cubicle.g2o) have indefinite information blocks, which g2o
// reads and no least-squares solver can use. `--clip-information` sets every negative eigenvalue
// of such an edge's information to zero (Omega = V max(L, 0) V^T, the nearest positive
// semi-definite matrix); edges within the tolerance are left exactly as they were.
struct ClippedInformation {
  long long edges = 0;        // edges changed
  long long eigenvalues = 0;  // negative eigenvalues set to zero, over those edges
};
ClippedInformation clip_negative_information(PoseGraph& graph);

// The edge a.from -> b.to that is a followed by b (a.to must be b.from). The composed information
// is the inverse of the composed covariance; a singular information matrix is inverted on its
// range (pseudo-inverse), so an unconstrained direction stays unconstrained.
GraphEdge compose_edges(const GraphEdge& a, const GraphEdge& b, int dimension);

// A graph with edges but no VERTEX lines: vertices for every id the edges name, the lowest id at
// the identity and each next one by composing the sequential edges (i -> i + 1) from it. Ids not
// reached through sequential edges from the lowest id start a new chain at the identity. Returns
// the number of vertices added (0 when the graph already has vertices). The added vertices come
// first in the file order, so a rewrite writes them before the edges.
std::size_t initial_guess_from_sequential_edges(PoseGraph& graph);

}  // namespace gaittrust
