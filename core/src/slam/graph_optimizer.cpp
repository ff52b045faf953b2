#include <ceres/ceres.h>
#include <ceres/product_manifold.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/slam/graph_algebra.hpp>
#include <gaittrust/slam/graph_optimizer.hpp>
#include <gaittrust/text/number_format.hpp>
#include <limits>
#include <memory>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <thread>
#include <unordered_map>

namespace gaittrust {

namespace {

constexpr double kPi = std::numbers::pi;

// The angle a + 2 pi k in (-pi, pi]; written with ceil so that automatic derivatives pass through
// (ceil's derivative is zero).
template <typename T>
T wrap_angle(const T& a) {
  using std::ceil;
  return a - T(2.0 * kPi) * ceil((a - T(kPi)) / T(2.0 * kPi));
}

// Edge EDGE_SE2 i j: e = (x, y, theta) of Z^-1 (X_i^-1 X_j), parameters (x, y, theta) per vertex.
struct Se2EdgeCost {
  Eigen::Matrix3d sqrt_information;
  double z_x, z_y, z_theta, z_cos, z_sin;

  template <typename T>
  bool operator()(const T* a, const T* b, T* residual) const {
    using std::cos;
    using std::sin;
    const T ca = cos(a[2]), sa = sin(a[2]);
    const T dx = b[0] - a[0], dy = b[1] - a[1];
    // X_i^-1 X_j, then Z^-1 of it.
    const T rx = ca * dx + sa * dy - z_x, ry = -sa * dx + ca * dy - z_y;
    Eigen::Matrix<T, 3, 1> e;
    e << z_cos * rx + z_sin * ry, -z_sin * rx + z_cos * ry, wrap_angle(b[2] - a[2] - z_theta);
    Eigen::Map<Eigen::Matrix<T, 3, 1>> r(residual);
    r = sqrt_information.cast<T>() * e;
    return true;
  }
};

// Edge EDGE_SE3:QUAT i j: e = (t, q_vec) of Z^-1 (X_i^-1 X_j) with q's w >= 0; parameters
// (x, y, z, qx, qy, qz, qw) per vertex, the quaternion kept unit by the manifold.
struct Se3EdgeCost {
  Eigen::Matrix<double, 6, 6> sqrt_information;
  Eigen::Quaterniond z_inverse_rotation;
  Eigen::Vector3d z_translation;

  template <typename T>
  bool operator()(const T* a, const T* b, T* residual) const {
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> ta(a), tb(b);
    const Eigen::Map<const Eigen::Quaternion<T>> qa(a + 3), qb(b + 3);
    const Eigen::Quaternion<T> qa_inverse = qa.conjugate();
    const Eigen::Quaternion<T> zq = z_inverse_rotation.cast<T>();
    const Eigen::Matrix<T, 3, 1> t_rel = qa_inverse * (tb - ta);
    const Eigen::Quaternion<T> q_err = zq * (qa_inverse * qb);
    Eigen::Matrix<T, 6, 1> e;
    e.template head<3>() = zq * (t_rel - z_translation.cast<T>());
    e.template tail<3>() = q_err.w() < T(0) ? (-q_err.vec()).eval() : q_err.vec();
    Eigen::Map<Eigen::Matrix<T, 6, 1>> r(residual);
    r = sqrt_information.cast<T>() * e;
    return true;
  }
};

int block_size(int dimension) {
  return dimension == 3 ? 7 : 3;
}

std::string edge_where(const GraphOptimizerOptions& o, const GraphEdge& e, std::size_t index) {
  if (o.lines != nullptr && index < o.lines->edges.size()) {
    return "line " + std::to_string(o.lines->edges[index]);
  }
  return "edge " + std::to_string(index + 1) + " (" + std::to_string(e.from) + " -> " +
         std::to_string(e.to) + ")";
}

// L with L^T L = Omega for a finite, positive semi-definite Omega (InputError otherwise).
Eigen::MatrixXd sqrt_information_of(const GraphEdge& e, int dimension,
                                    const GraphOptimizerOptions& o, std::size_t index) {
  const Eigen::MatrixXd omega = information_of(e, dimension);
  if (!omega.allFinite()) {
    throw InputError(o.source, edge_where(o, e, index),
                     "expected finite information matrix entries");
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(omega);
  const Eigen::VectorXd& ev = es.eigenvalues();
  const double scale = std::max(ev.cwiseAbs().maxCoeff(), std::numeric_limits<double>::min());
  if (ev.minCoeff() < -kIndefiniteInformationTolerance * scale) {
    throw InputError(o.source, edge_where(o, e, index),
                     "expected a positive semi-definite information matrix, got an eigenvalue " +
                         io::format_number(ev.minCoeff()) +
                         " (to go on, --clip-information of graph optimize or replay sets "
                         "negative eigenvalues to zero)");
  }
  return ev.cwiseMax(0.0).cwiseSqrt().asDiagonal() * es.eigenvectors().transpose();
}

ceres::CostFunction* cost_function_of(const GraphEdge& e, int dimension,
                                      const Eigen::MatrixXd& sqrt_information) {
  const auto& z = e.measurement;
  if (dimension == 3) {
    auto* f = new Se3EdgeCost;
    f->sqrt_information = sqrt_information;
    f->z_inverse_rotation = Eigen::Quaterniond(z[6], z[3], z[4], z[5]).normalized().conjugate();
    f->z_translation = Eigen::Vector3d(z[0], z[1], z[2]);
    return new ceres::AutoDiffCostFunction<Se3EdgeCost, 6, 7, 7>(f);
  }
  auto* f = new Se2EdgeCost{sqrt_information, z[0], z[1], z[2], std::cos(z[2]), std::sin(z[2])};
  return new ceres::AutoDiffCostFunction<Se2EdgeCost, 3, 3, 3>(f);
}

// The solver's parameters of one vertex: a unit quaternion (3D); the angle as it is (2D).
void load_parameters(const std::vector<double>& estimate, int dimension, double* p) {
  std::copy(estimate.begin(), estimate.end(), p);
  if (dimension == 3) {
    Eigen::Map<Eigen::Quaterniond> q(p + 3);
    q.normalize();
  }
}

// And back to g2o numbers: w >= 0, angle in (-pi, pi].
std::vector<double> estimate_of(const double* p, int dimension) {
  std::vector<double> out(p, p + block_size(dimension));
  if (dimension == 3) {
    Eigen::Map<Eigen::Quaterniond> q(out.data() + 3);
    q.normalize();
    if (q.w() < 0) {
      q.coeffs() = -q.coeffs();
    }
  } else {
    out[2] = wrap_angle(out[2]);
  }
  return out;
}

class ProgressCallback : public ceres::IterationCallback {
 public:
  ProgressCallback(const std::function<bool(const GraphOptimizerProgress&)>& f, bool* stopped)
      : f_(f), stopped_(stopped) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    if (f_({s.iteration, 2.0 * s.cost, s.step_is_successful})) {
      return ceres::SOLVER_CONTINUE;
    }
    *stopped_ = true;
    return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
  }

 private:
  const std::function<bool(const GraphOptimizerProgress&)>& f_;
  bool* stopped_;
};

struct DisjointSets {
  std::vector<std::size_t> parent;
  explicit DisjointSets(std::size_t n) : parent(n) {
    std::iota(parent.begin(), parent.end(), std::size_t{0});
  }
  std::size_t root(std::size_t i) {
    while (parent[i] != i) {
      parent[i] = parent[parent[i]];
      i = parent[i];
    }
    return i;
  }
  void join(std::size_t a, std::size_t b) { parent[root(a)] = root(b); }
};

// The held vertices (as indices): the file's FIX ids, else options.fix, else the first vertex.
std::vector<std::size_t> gauge_of(const PoseGraph& g, const GraphOptimizerOptions& o,
                                  const std::unordered_map<long long, std::size_t>& index) {
  std::vector<std::size_t> out;
  if (!g.fixed.empty()) {
    for (std::size_t k = 0; k < g.fixed.size(); ++k) {
      const auto it = index.find(g.fixed[k]);
      if (it == index.end()) {
        const std::string where = o.lines != nullptr && k < o.lines->fixed.size()
                                      ? "line " + std::to_string(o.lines->fixed[k])
                                      : "FIX";
        throw InputError(
            o.source, where,
            "expected FIX to name a vertex of the graph, got " + std::to_string(g.fixed[k]));
      }
      out.push_back(it->second);
    }
  } else if (!o.fix.empty()) {
    for (long long id : o.fix) {
      const auto it = index.find(id);
      if (it == index.end()) {
        throw InputError(
            "--fix", "",
            "expected the id of a vertex of " + o.source + ", got " + std::to_string(id));
      }
      out.push_back(it->second);
    }
  } else {
    out.push_back(0);
  }
  return out;
}

void check_connected(const PoseGraph& g, const GraphOptimizerOptions& o,
                     const std::unordered_map<long long, std::size_t>& index,
                     const std::vector<std::size_t>& gauge) {
  DisjointSets sets(g.vertices.size());
  for (const auto& e : g.edges) {
    sets.join(index.at(e.from), index.at(e.to));
  }
  std::vector<char> held(g.vertices.size(), 0);
  for (std::size_t i : gauge) {
    held[sets.root(i)] = 1;
  }
  std::size_t loose = 0, first = 0;
  for (std::size_t i = 0; i < g.vertices.size(); ++i) {
    if (!held[sets.root(i)]) {
      if (loose++ == 0) {
        first = i;
      }
    }
  }
  if (loose > 0) {
    throw InputError(o.source, "",
                     "expected every vertex tied by edges to a fixed vertex, got " +
                         std::to_string(loose) + " vertices that are not (the first is vertex " +
                         std::to_string(g.vertices[first].id) +
                         "); add FIX lines or --fix for each part");
  }
}

bool has_information(const GraphEdge& e) {
  return std::any_of(e.information.begin(), e.information.end(), [](double v) { return v != 0.0; });
}

// fix_each_part: the parts that edges with information make, each held at its first vertex (file
// order) unless it holds a vertex of `gauge` already. Returns the number of parts.
std::size_t hold_each_part(const PoseGraph& g,
                           const std::unordered_map<long long, std::size_t>& index,
                           std::vector<std::size_t>& gauge) {
  DisjointSets sets(g.vertices.size());
  for (const auto& e : g.edges) {
    if (has_information(e)) {
      sets.join(index.at(e.from), index.at(e.to));
    }
  }
  std::vector<char> held(g.vertices.size(), 0), seen(g.vertices.size(), 0);
  for (std::size_t i : gauge) {
    held[sets.root(i)] = 1;
  }
  std::size_t parts = 0;
  for (std::size_t i = 0; i < g.vertices.size(); ++i) {
    const std::size_t r = sets.root(i);
    if (!seen[r]) {
      seen[r] = 1;
      ++parts;
      if (!held[r]) {
        held[r] = 1;
        gauge.push_back(i);
      }
    }
  }
  return parts;
}

}  // namespace

const char* robust_kernel_name(RobustKernel kernel) {
  switch (kernel) {
    case RobustKernel::huber:
      return "huber";
    case RobustKernel::cauchy:
      return "cauchy";
    default:
      return "none";
  }
}

std::vector<double> g2o_edge_error(const GraphEdge& edge, const std::vector<double>& from,
                                   const std::vector<double>& to, int dimension) {
  const Eigen::Isometry3d err = pose_of(edge.measurement, dimension).inverse() *
                                pose_of(from, dimension).inverse() * pose_of(to, dimension);
  const Eigen::Vector3d t = err.translation();
  if (dimension == 3) {
    Eigen::Quaterniond q(err.linear());
    if (q.w() < 0) {
      q.coeffs() = -q.coeffs();
    }
    return {t.x(), t.y(), t.z(), q.x(), q.y(), q.z()};
  }
  return {t.x(), t.y(), wrap_angle(to[2] - from[2] - edge.measurement[2])};
}

namespace {

// Each edge's term of g2o's chi2, e^T Omega e.
std::vector<double> edge_chi2_terms(const PoseGraph& g) {
  std::unordered_map<long long, const GraphVertex*> by_id;
  for (const auto& v : g.vertices) {
    by_id.emplace(v.id, &v);
  }
  std::vector<double> terms;
  terms.reserve(g.edges.size());
  for (const auto& e : g.edges) {
    const auto err =
        g2o_edge_error(e, by_id.at(e.from)->estimate, by_id.at(e.to)->estimate, g.dimension);
    const Eigen::Map<const Eigen::VectorXd> ev(err.data(), static_cast<Eigen::Index>(err.size()));
    terms.push_back(ev.dot(information_of(e, g.dimension) * ev));
  }
  return terms;
}

// A chi2 that is not a finite number cannot be reported or minimised (JSON would say null and
// the solver "converged"): an error naming the first edge whose term is not finite.
double finite_chi2(const PoseGraph& g, const GraphOptimizerOptions& o, const std::string& when) {
  const std::vector<double> terms = edge_chi2_terms(g);
  double chi2 = 0.0;
  for (std::size_t k = 0; k < terms.size(); ++k) {
    if (!std::isfinite(terms[k])) {
      throw InputError(o.source, edge_where(o, g.edges[k], k),
                       "expected an edge whose chi2 is finite " + when +
                           " (its vertices or measurement are too large: the error weighted "
                           "by the information overflows double)");
    }
    chi2 += terms[k];
  }
  if (!std::isfinite(chi2)) {
    throw InputError(o.source, "",
                     "expected a finite chi2 " + when +
                         ", got a sum over the edges that overflows "
                         "double");
  }
  return chi2;
}

}  // namespace

double graph_chi2(const PoseGraph& g) {
  double chi2 = 0.0;
  for (double term : edge_chi2_terms(g)) {
    chi2 += term;
  }
  return chi2;
}

std::vector<double> optimizer_edge_residual(const GraphEdge& edge, const std::vector<double>& from,
                                            const std::vector<double>& to, int dimension) {
  GraphOptimizerOptions o;
  o.source = "edge";
  const std::unique_ptr<ceres::CostFunction> f(
      cost_function_of(edge, dimension, sqrt_information_of(edge, dimension, o, 0)));
  std::vector<double> a(block_size(dimension)), b(block_size(dimension));
  load_parameters(from, dimension, a.data());
  load_parameters(to, dimension, b.data());
  const double* parameters[] = {a.data(), b.data()};
  std::vector<double> r(static_cast<std::size_t>(f->num_residuals()));
  if (!f->Evaluate(parameters, r.data(), nullptr)) {
    throw std::runtime_error("optimizer_edge_residual: evaluation failed");
  }
  return r;
}

namespace {

// The parameter blocks of every vertex (n = block_size numbers each), in vertex order.
struct GraphParameters {
  GraphParameters(const PoseGraph& g, const std::unordered_map<long long, std::size_t>& index)
      : n(block_size(g.dimension)),
        index(index),
        x(g.vertices.size() * static_cast<std::size_t>(n)) {
    for (std::size_t i = 0; i < g.vertices.size(); ++i) {
      load_parameters(g.vertices[i].estimate, g.dimension, of_vertex(i));
    }
  }
  double* of_vertex(std::size_t i) { return &x[i * static_cast<std::size_t>(n)]; }
  double* of_id(long long id) { return of_vertex(index.at(id)); }

  int n;
  const std::unordered_map<long long, std::size_t>& index;
  std::vector<double> x;
};

// One residual block per edge (none for an edge from a vertex to itself: a constant term of
// chi2), the SE(3) manifold on 3D blocks, the gauge held constant.
void add_graph_terms(ceres::Problem& problem, const PoseGraph& g, GraphParameters& x,
                     const std::vector<Eigen::MatrixXd>& sqrt_information,
                     ceres::LossFunction* loss, ceres::Manifold* se3,
                     const std::vector<std::size_t>& gauge) {
  for (std::size_t k = 0; k < g.edges.size(); ++k) {
    const GraphEdge& e = g.edges[k];
    if (e.from == e.to) {
      continue;
    }
    problem.AddResidualBlock(cost_function_of(e, g.dimension, sqrt_information[k]), loss,
                             x.of_id(e.from), x.of_id(e.to));
  }
  if (g.dimension == 3) {
    for (std::size_t i = 0; i < g.vertices.size(); ++i) {
      double* p = x.of_vertex(i);
      if (problem.HasParameterBlock(p)) {
        problem.SetManifold(p, se3);
      }
    }
  }
  for (std::size_t i : gauge) {
    double* p = x.of_vertex(i);
    if (problem.HasParameterBlock(p)) {
      problem.SetParameterBlockConstant(p);
    }
  }
}

ceres::Solver::Options solver_options(const GraphOptimizerOptions& o) {
  ceres::Solver::Options so;
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  so.sparse_linear_algebra_library_type =
      ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE) ? ceres::SUITE_SPARSE
                                                                            : ceres::EIGEN_SPARSE;
  const unsigned cores = std::thread::hardware_concurrency();
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  so.num_threads = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, cores));
  so.max_num_iterations = o.max_iterations;
  // Ceres' default (1e4) damps the first steps of a good start, like the files' own vertices,
  // into twice as many iterations (sphere2500: 20 instead of 10); much larger ones (1e8) let a
  // poor start run into a worse local minimum (SE-Sync's sphere_bignoise_vertex3).
  so.initial_trust_region_radius = 1e6;
  // Tight tolerances: results are compared with other optimisers' minima. From a good start
  // they cost a step or two more than Ceres' defaults.
  so.function_tolerance = 1e-12;
  so.gradient_tolerance = 1e-12;
  so.parameter_tolerance = 1e-12;
  return so;
}

void solve(ceres::Problem& problem, const GraphOptimizerOptions& o, GraphOptimizationResult& res) {
  ceres::Solver::Options so = solver_options(o);
  bool stopped = false;
  ProgressCallback callback(o.on_iteration, &stopped);
  if (o.on_iteration) {
    so.callbacks.push_back(&callback);
  }
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  // Ceres records the starting point as iteration 0 (and counts it as a successful step).
  res.iterations = std::max(0, static_cast<int>(summary.iterations.size()) - 1);
  res.converged = summary.termination_type == ceres::CONVERGENCE;
  res.stopped = stopped;
  res.linear_solver_s = summary.linear_solver_time_in_seconds;
  res.residual_s = summary.residual_evaluation_time_in_seconds;
  res.jacobian_s = summary.jacobian_evaluation_time_in_seconds;
  res.solver_total_s = summary.total_time_in_seconds;
  res.solver_report = summary.FullReport();
}

// The optimised estimates into the graph (all checked finite first); held vertices keep the
// file's numbers exactly.
void store_estimates(PoseGraph& g, GraphParameters& x, const std::vector<std::size_t>& gauge) {
  std::vector<std::vector<double>> estimates(g.vertices.size());
  for (std::size_t i = 0; i < g.vertices.size(); ++i) {
    estimates[i] = estimate_of(x.of_vertex(i), g.dimension);
    for (double v : estimates[i]) {
      if (!std::isfinite(v)) {
        throw std::runtime_error("the optimiser produced a non-finite estimate for vertex " +
                                 std::to_string(g.vertices[i].id));
      }
    }
  }
  std::vector<char> held(g.vertices.size(), 0);
  for (std::size_t i : gauge) {
    held[i] = 1;
  }
  for (std::size_t i = 0; i < g.vertices.size(); ++i) {
    if (!held[i]) {
      g.vertices[i].estimate = std::move(estimates[i]);
    }
  }
}

}  // namespace

GraphOptimizationResult optimize_graph(PoseGraph& g, const GraphOptimizerOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  GraphOptimizationResult res;
  res.initialised_vertices = initial_guess_from_sequential_edges(g);
  res.dimension = g.dimension;
  res.vertices = static_cast<long long>(g.vertices.size());
  res.edges = static_cast<long long>(g.edges.size());
  res.robust = o.robust;
  res.robust_width = o.robust == RobustKernel::none ? 0.0 : o.robust_width;
  if (g.vertices.empty()) {
    return res;
  }
  if (g.dimension != 2 && g.dimension != 3) {
    throw std::invalid_argument("optimize_graph: dimension must be 2 or 3");
  }
  if (o.robust != RobustKernel::none && !(o.robust_width > 0.0 && std::isfinite(o.robust_width))) {
    throw std::invalid_argument("optimize_graph: the robust kernel's width must be finite and > 0");
  }

  std::unordered_map<long long, std::size_t> index;
  for (std::size_t i = 0; i < g.vertices.size(); ++i) {
    index.emplace(g.vertices[i].id, i);
  }
  for (const auto& e : g.edges) {
    if (!index.count(e.from) || !index.count(e.to)) {
      throw std::invalid_argument("optimize_graph: an edge names a vertex the graph lacks");
    }
  }
  // Every input check comes before any work.
  std::vector<Eigen::MatrixXd> sqrt_information;
  sqrt_information.reserve(g.edges.size());
  for (std::size_t k = 0; k < g.edges.size(); ++k) {
    sqrt_information.push_back(sqrt_information_of(g.edges[k], g.dimension, o, k));
  }
  std::vector<std::size_t> gauge = gauge_of(g, o, index);
  if (o.fix_each_part) {
    res.parts = hold_each_part(g, index, gauge);
  } else {
    check_connected(g, o, index, gauge);
    res.parts = 1;
  }
  for (std::size_t i : gauge) {
    res.gauge.push_back(g.vertices[i].id);
  }
  res.chi2_initial = finite_chi2(g, o, "at the start");

  GraphParameters x(g, index);
  std::unique_ptr<ceres::LossFunction> loss;
  if (o.robust == RobustKernel::huber) {
    loss = std::make_unique<ceres::HuberLoss>(o.robust_width);
  } else if (o.robust == RobustKernel::cauchy) {
    loss = std::make_unique<ceres::CauchyLoss>(o.robust_width);
  }
  ceres::ProductManifold<ceres::EuclideanManifold<3>, ceres::EigenQuaternionManifold> se3;
  ceres::Problem::Options po;
  po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  po.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  add_graph_terms(problem, g, x, sqrt_information, loss.get(), &se3, gauge);
  const bool anything_free = problem.NumResidualBlocks() > 0 &&
                             problem.NumParameterBlocks() > static_cast<int>(gauge.size());
  if (anything_free && o.max_iterations > 0) {
    solve(problem, o, res);
  } else {
    res.converged = !anything_free;  // nothing to move: already at the minimum
  }
  store_estimates(g, x, gauge);
  res.chi2_final = finite_chi2(g, o, "after the optimisation");
  res.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return res;
}

}  // namespace gaittrust
