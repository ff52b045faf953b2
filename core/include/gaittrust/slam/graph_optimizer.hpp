#pragma once
// Pose-graph optimisation: Levenberg-Marquardt over SE(2) or SE(3) (a unit quaternion manifold)
// with a sparse Cholesky solver, minimising g2o's chi2 (docs/conventions.md, "Pose-graph
// optimisation"): the sum over edges of e^T Omega e, e the g2o error of Z^-1 (X_i^-1 X_j).
// Ceres Solver does the work; no header of it is needed to use this one.
#include <functional>
#include <gaittrust/slam/graph_source_lines.hpp>
#include <gaittrust/slam/pose_graph.hpp>
#include <string>
#include <vector>

namespace gaittrust {

// Robust kernels on one edge's chi2 s = e^T Omega e, with width w (in the units of sqrt(s)):
// huber: s if s <= w^2, else 2 w sqrt(s) - w^2; cauchy: w^2 log(1 + s / w^2) (as g2o's).
enum class RobustKernel { none, huber, cauchy };

const char* robust_kernel_name(RobustKernel kernel);

struct GraphOptimizerProgress {
  int iteration = 0;       // Levenberg-Marquardt steps tried so far
  double objective = 0.0;  // the (robustified) chi2 being minimised
  bool step_accepted = false;
};

struct GraphOptimizerOptions {
  int max_iterations = 500;  // slow graphs (torus-like) need a few hundred
  RobustKernel robust = RobustKernel::none;
  double robust_width = 1.0;
  // The gauge when the graph has no FIX vertices; else the first vertex (file order) is held.
  std::vector<long long> fix;
  // A graph in several parts (a replay's gated graph with gaps it could not bridge, or edges whose
  // trust weight is 0): instead of the error for vertices not tied to the gauge, the first vertex
  // (file order) of every part without a held vertex is held too. Parts are joined only by edges
  // with some non-zero information (a zero-weight edge constrains nothing).
  bool fix_each_part = false;
  int threads = 0;  // 0: every core
  // For error messages: the graph's file and, when it was read from one, where its edges and FIX
  // ids are (io::g2o_line_numbers); without lines the edge is named by its index and ids.
  std::string source;
  const GraphSourceLines* lines = nullptr;
  // Called after every step; returning false stops the solver there (the result so far is kept,
  // `stopped` is set). For a GUI that optimises in the background.
  std::function<bool(const GraphOptimizerProgress&)> on_iteration;
};

struct GraphOptimizationResult {
  int dimension = 0;
  long long vertices = 0, edges = 0;
  double chi2_initial = 0.0, chi2_final = 0.0;  // plain g2o chi2, never robustified
  int iterations = 0;                           // steps tried (accepted and rejected)
  bool converged = false;                       // a tolerance was met before max_iterations
  bool stopped = false;                         // on_iteration returned false
  double time_s = 0.0;                          // wall time of optimize_graph
  RobustKernel robust = RobustKernel::none;
  double robust_width = 0.0;
  std::vector<long long> gauge;          // the vertices held fixed
  std::size_t parts = 0;                 // fix_each_part: parts, each with its own gauge; else 1
  std::size_t initialised_vertices = 0;  // added by composing sequential edges (no VERTEX lines)
  // Where the solver's time went (seconds), and its own summary, for performance work.
  double linear_solver_s = 0.0, residual_s = 0.0, jacobian_s = 0.0, solver_total_s = 0.0;
  std::string solver_report;
};

// Optimises the vertex estimates of `graph` in place; everything else of it is untouched. A graph
// without vertices first gets them by composing its sequential edges
// (initial_guess_from_sequential_edges). Throws InputError naming options.source (and the line,
// when known) for non-finite or not positive semi-definite information, a FIX or `fix` id that is
// not a vertex, or vertices that no chain of edges ties to the gauge (how many, and the first in
// file order). A graph that does not converge within max_iterations is not an error. The written
// estimates are finite: unit quaternions with w >= 0, angles in (-pi, pi].
GraphOptimizationResult optimize_graph(PoseGraph& graph, const GraphOptimizerOptions& options);

// g2o's error vector of one edge for the given end estimates (g2o numbers: x y theta, or
// x y z qx qy qz qw), and the graph's chi2 over all edges (its vertices must include every vertex
// its edges name).
std::vector<double> g2o_edge_error(const GraphEdge& edge, const std::vector<double>& from,
                                   const std::vector<double>& to, int dimension);
double graph_chi2(const PoseGraph& graph);

// The residual the solver minimises for one edge, r = L e with L^T L = Omega (so |r|^2 is the
// edge's chi2), evaluated through the very cost function the optimiser builds. For tests.
std::vector<double> optimizer_edge_residual(const GraphEdge& edge, const std::vector<double>& from,
                                            const std::vector<double>& to, int dimension);

}  // namespace gaittrust
