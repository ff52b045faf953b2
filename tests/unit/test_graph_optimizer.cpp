// The pose-graph optimiser: its residual against a plain implementation of g2o's error, the gauge,
// graphs whose optimum is known in closed form, robust kernels, bad input and the CLI's report.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gaittrust/error.hpp>
#include <gaittrust/io/g2o_file.hpp>
#include <gaittrust/io/g2o_line_numbers.hpp>
#include <gaittrust/slam/graph_algebra.hpp>
#include <gaittrust/slam/graph_optimizer.hpp>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>

#include "../support/run_program.hpp"

using namespace gaittrust;
namespace fs = std::filesystem;

namespace {

constexpr double kPi = std::numbers::pi;

// ---- A plain implementation of g2o's error, with homogeneous matrices and nothing shared with
// the library (docs/conventions.md, "Pose-graph optimisation").

Eigen::Matrix3d se2_matrix(const std::vector<double>& p) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  m << std::cos(p[2]), -std::sin(p[2]), p[0], std::sin(p[2]), std::cos(p[2]), p[1], 0, 0, 1;
  return m;
}

// Unit quaternion (x, y, z, w) to a rotation matrix, written out.
Eigen::Matrix3d rotation_of(double x, double y, double z, double w) {
  const double n = std::sqrt(x * x + y * y + z * z + w * w);
  x /= n, y /= n, z /= n, w /= n;
  Eigen::Matrix3d r;
  r << 1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w),  //
      2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w),   //
      2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y);
  return r;
}

Eigen::Matrix4d se3_matrix(const std::vector<double>& p) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = rotation_of(p[3], p[4], p[5], p[6]);
  m.topRightCorner<3, 1>() = Eigen::Vector3d(p[0], p[1], p[2]);
  return m;
}

// The quaternion of a rotation matrix (the branch with the largest diagonal term), w >= 0.
Eigen::Vector4d quaternion_of(const Eigen::Matrix3d& r) {
  Eigen::Vector4d q;  // x y z w
  const double tr = r.trace();
  if (tr > r(0, 0) && tr > r(1, 1) && tr > r(2, 2)) {
    const double s = 2 * std::sqrt(1 + tr);
    q << (r(2, 1) - r(1, 2)) / s, (r(0, 2) - r(2, 0)) / s, (r(1, 0) - r(0, 1)) / s, s / 4;
  } else if (r(0, 0) > r(1, 1) && r(0, 0) > r(2, 2)) {
    const double s = 2 * std::sqrt(1 + r(0, 0) - r(1, 1) - r(2, 2));
    q << s / 4, (r(0, 1) + r(1, 0)) / s, (r(0, 2) + r(2, 0)) / s, (r(2, 1) - r(1, 2)) / s;
  } else if (r(1, 1) > r(2, 2)) {
    const double s = 2 * std::sqrt(1 + r(1, 1) - r(0, 0) - r(2, 2));
    q << (r(0, 1) + r(1, 0)) / s, s / 4, (r(1, 2) + r(2, 1)) / s, (r(0, 2) - r(2, 0)) / s;
  } else {
    const double s = 2 * std::sqrt(1 + r(2, 2) - r(0, 0) - r(1, 1));
    q << (r(0, 2) + r(2, 0)) / s, (r(1, 2) + r(2, 1)) / s, s / 4, (r(1, 0) - r(0, 1)) / s;
  }
  return q[3] < 0 ? Eigen::Vector4d(-q) : q;
}

Eigen::VectorXd plain_error(const GraphEdge& e, const std::vector<double>& a,
                            const std::vector<double>& b, int dimension) {
  if (dimension == 2) {
    const Eigen::Matrix3d m =
        se2_matrix(e.measurement).inverse() * se2_matrix(a).inverse() * se2_matrix(b);
    double th = std::atan2(m(1, 0), m(0, 0));
    if (th <= -kPi) {
      th += 2 * kPi;
    }
    return Eigen::Vector3d(m(0, 2), m(1, 2), th);
  }
  const Eigen::Matrix4d m =
      se3_matrix(e.measurement).inverse() * se3_matrix(a).inverse() * se3_matrix(b);
  const Eigen::Vector4d q = quaternion_of(m.topLeftCorner<3, 3>());
  Eigen::VectorXd out(6);
  out << m(0, 3), m(1, 3), m(2, 3), q[0], q[1], q[2];
  return out;
}

// Unpacking the file's upper triangle is not under test here.
Eigen::MatrixXd full_information(const GraphEdge& e, int n) {
  return information_of(e, n == 6 ? 3 : 2);
}

std::vector<double> upper(const Eigen::MatrixXd& m) {
  return upper_triangle_of(m);
}

std::vector<double> random_pose(std::mt19937& rng, int dimension) {
  std::uniform_real_distribution<double> u(-3.0, 3.0), a(-kPi, kPi), q(-1.0, 1.0);
  if (dimension == 2) {
    return {u(rng), u(rng), a(rng)};
  }
  Eigen::Vector4d v(q(rng), q(rng), q(rng), q(rng));
  v.normalize();
  return {u(rng), u(rng), u(rng), v[0], v[1], v[2], v[3]};
}

// A random positive definite information matrix (A A^T + I, A with entries in [-s, s]).
std::vector<double> random_information(std::mt19937& rng, int n, double s = 3.0) {
  std::uniform_real_distribution<double> u(-s, s);
  Eigen::MatrixXd a(n, n);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      a(r, c) = u(rng);
    }
  }
  return upper(a * a.transpose() + Eigen::MatrixXd::Identity(n, n));
}

std::vector<double> identity_information(int n, double w = 1.0) {
  return upper(w * Eigen::MatrixXd::Identity(n, n));
}

void check_residual_matches_plain_formula(int dimension) {
  std::mt19937 rng(11 + dimension);
  const int n = dimension == 3 ? 6 : 3;
  for (int trial = 0; trial < 300; ++trial) {
    GraphEdge e{0, 1, random_pose(rng, dimension), random_information(rng, n)};
    const auto a = random_pose(rng, dimension), b = random_pose(rng, dimension);
    const Eigen::VectorXd err = plain_error(e, a, b, dimension);
    const auto lib = g2o_edge_error(e, a, b, dimension);
    for (int k = 0; k < n; ++k) {
      EXPECT_NEAR(lib[static_cast<std::size_t>(k)], err[k], 1e-9) << "trial " << trial;
    }
    const auto r = optimizer_edge_residual(e, a, b, dimension);
    const Eigen::Map<const Eigen::VectorXd> rv(r.data(), n);
    const double chi2 = err.dot(full_information(e, n) * err);
    EXPECT_NEAR(rv.squaredNorm(), chi2, 1e-9 * (1.0 + chi2)) << "trial " << trial;
    // With unit information the residual is the error itself, component by component.
    e.information = identity_information(n);
    const auto r1 = optimizer_edge_residual(e, a, b, dimension);
    for (int k = 0; k < n; ++k) {
      EXPECT_NEAR(r1[static_cast<std::size_t>(k)], err[k], 1e-9) << "trial " << trial;
    }
  }
}

PoseGraph two_vertex_graph(int dimension) {
  PoseGraph g;
  g.dimension = dimension;
  g.vertices = {
      {0, dimension == 3 ? std::vector<double>{0, 0, 0, 0, 0, 0, 1} : std::vector<double>{0, 0, 0}},
      {1, dimension == 3 ? std::vector<double>{0.5, 0.5, 0.5, 0, 0, 0, 1}
                         : std::vector<double>{0.5, 0.5, 0.5}}};
  g.order = {{'v', 0}, {'v', 1}};
  return g;
}

void add_edge(PoseGraph& g, GraphEdge e) {
  g.order.emplace_back('e', g.edges.size());
  g.edges.push_back(std::move(e));
}

// A noisy 2D square loop of 8 vertices with a loop closure: something to optimise.
PoseGraph noisy_loop() {
  PoseGraph g;
  g.dimension = 2;
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.05);
  for (int i = 0; i < 8; ++i) {
    g.order.emplace_back('v', g.vertices.size());
    g.vertices.push_back({i, {i + noise(rng), noise(rng), noise(rng)}});
  }
  for (int i = 0; i < 7; ++i) {
    add_edge(g, {i, i + 1, {1.0, 0.0, 0.05}, upper(Eigen::Vector3d(100, 100, 400).asDiagonal())});
  }
  add_edge(g, {0, 7, {6.5, 0.8, 0.3}, upper(Eigen::Vector3d(10, 10, 40).asDiagonal())});
  return g;
}

}  // namespace

TEST(GraphOptimizer, Se2ResidualMatchesPlainFormula) {
  check_residual_matches_plain_formula(2);
}

TEST(GraphOptimizer, Se3ResidualMatchesPlainFormula) {
  check_residual_matches_plain_formula(3);
}

TEST(GraphOptimizer, ErrorWrapsTheAngleAndTakesTheQuaternionWithPositiveW) {
  // 2D: measured +3 rad, actual -3 rad: the error is 2 pi - 6 rad, not -6.
  const GraphEdge e2{0, 1, {0, 0, 3.0}, identity_information(3)};
  EXPECT_NEAR(g2o_edge_error(e2, {0, 0, 0}, {0, 0, -3.0}, 2)[2], 2 * kPi - 6.0, 1e-12);
  // 3D: measured identity, actual 350 degrees about z: the error is the -10 degree rotation's
  // vector part, sin(-5 deg) about z (the w >= 0 representative).
  const GraphEdge e3{0, 1, {0, 0, 0, 0, 0, 0, 1}, identity_information(6)};
  const double half = 350.0 / 2 * kPi / 180;
  const auto err =
      g2o_edge_error(e3, {0, 0, 0, 0, 0, 0, 1}, {0, 0, 0, 0, 0, std::sin(half), std::cos(half)}, 3);
  EXPECT_NEAR(err[5], std::sin(-5.0 * kPi / 180), 1e-12);
  const auto r = optimizer_edge_residual(e3, {0, 0, 0, 0, 0, 0, 1},
                                         {0, 0, 0, 0, 0, std::sin(half), std::cos(half)}, 3);
  EXPECT_NEAR(r[5], std::sin(-5.0 * kPi / 180), 1e-12);
}

TEST(GraphOptimizer, TwoParallelEdgesGiveTheInformationWeightedMean2D) {
  // X_1 = (t, th): Z_k^-1 X_1 = (R_k^T (t - t_k), th - th_k), so translation and angle decouple:
  // t* = (sum A_k)^-1 sum A_k t_k with A_k = R_k Omega_k R_k^T, th* = sum w_k th_k / sum w_k.
  PoseGraph g = two_vertex_graph(2);
  const double th1 = 0.1, th2 = 0.3, w1 = 50, w2 = 150;
  Eigen::Matrix2d o1, o2;
  o1 << 40, 5, 5, 10;
  o2 << 20, -3, -3, 60;
  auto info = [](const Eigen::Matrix2d& o, double w) {
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    m.topLeftCorner<2, 2>() = o;
    m(2, 2) = w;
    return upper(m);
  };
  add_edge(g, {0, 1, {1.0, 0.2, th1}, info(o1, w1)});
  add_edge(g, {0, 1, {1.3, -0.1, th2}, info(o2, w2)});
  const Eigen::Rotation2Dd r1(th1), r2(th2);
  const Eigen::Matrix2d a1 = r1.matrix() * o1 * r1.matrix().transpose();
  const Eigen::Matrix2d a2 = r2.matrix() * o2 * r2.matrix().transpose();
  const Eigen::Vector2d t =
      (a1 + a2).inverse() * (a1 * Eigen::Vector2d(1.0, 0.2) + a2 * Eigen::Vector2d(1.3, -0.1));
  const double th = (w1 * th1 + w2 * th2) / (w1 + w2);
  const auto res = optimize_graph(g, {});
  EXPECT_TRUE(res.converged);
  // The solver stops when chi2 changes by less than 1e-12 of itself: chi2 is then exact to about
  // that, the vertices to about its square root.
  EXPECT_NEAR(g.vertices[1].estimate[0], t.x(), 1e-6);
  EXPECT_NEAR(g.vertices[1].estimate[1], t.y(), 1e-6);
  EXPECT_NEAR(g.vertices[1].estimate[2], th, 1e-6);
  const double chi2 = (t - Eigen::Vector2d(1.0, 0.2)).dot(a1 * (t - Eigen::Vector2d(1.0, 0.2))) +
                      (t - Eigen::Vector2d(1.3, -0.1)).dot(a2 * (t - Eigen::Vector2d(1.3, -0.1))) +
                      w1 * (th - th1) * (th - th1) + w2 * (th - th2) * (th - th2);
  EXPECT_NEAR(res.chi2_final, chi2, 1e-10 * chi2);
  EXPECT_GT(res.chi2_initial, res.chi2_final);
}

TEST(GraphOptimizer, TwoParallelEdgesGiveTheWeightedCircularMean3D) {
  // Rotations about z by a_k with isotropic rotation information w_k: the error's vector part is
  // sin((b - a_k) / 2) z, so the optimum b = atan2(sum w sin a, sum w cos a), not the arithmetic
  // mean (that would be an angle error). Translations decouple as in 2D.
  PoseGraph g = two_vertex_graph(3);
  const double a1 = 0.2, a2 = 1.4, w1 = 100, w2 = 300;
  auto edge = [](double a, double w, const Eigen::Vector3d& t, double wt) {
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(6, 6);
    m.topLeftCorner<3, 3>() = wt * Eigen::Matrix3d::Identity();
    m.bottomRightCorner<3, 3>() = w * Eigen::Matrix3d::Identity();
    return GraphEdge{0, 1, {t.x(), t.y(), t.z(), 0, 0, std::sin(a / 2), std::cos(a / 2)}, upper(m)};
  };
  add_edge(g, edge(a1, w1, {1.0, 0.0, 0.5}, 10));
  add_edge(g, edge(a2, w2, {0.0, 1.0, -0.5}, 30));
  const double b =
      std::atan2(w1 * std::sin(a1) + w2 * std::sin(a2), w1 * std::cos(a1) + w2 * std::cos(a2));
  // Isotropic translation information: A_k = wt_k I, t* = the weighted mean of the t_k.
  const Eigen::Vector3d t =
      (10 * Eigen::Vector3d(1.0, 0.0, 0.5) + 30 * Eigen::Vector3d(0, 1, -0.5)) / 40;
  const auto res = optimize_graph(g, {});
  EXPECT_TRUE(res.converged);
  const auto& x = g.vertices[1].estimate;
  EXPECT_NEAR(x[0], t.x(), 1e-6);
  EXPECT_NEAR(x[1], t.y(), 1e-6);
  EXPECT_NEAR(x[2], t.z(), 1e-6);
  EXPECT_NEAR(x[3], 0.0, 1e-6);
  EXPECT_NEAR(x[4], 0.0, 1e-6);
  EXPECT_NEAR(x[5], std::sin(b / 2), 1e-6);
  EXPECT_NEAR(x[6], std::cos(b / 2), 1e-6);
  // The arithmetic mean of the angles is far from it: the test tells the two conventions apart.
  EXPECT_GT(std::abs((w1 * a1 + w2 * a2) / (w1 + w2) - b), 1e-2);
  const double chi2 = 10 * (t - Eigen::Vector3d(1.0, 0.0, 0.5)).squaredNorm() +
                      30 * (t - Eigen::Vector3d(0, 1, -0.5)).squaredNorm() +
                      w1 * std::pow(std::sin((b - a1) / 2), 2) +
                      w2 * std::pow(std::sin((b - a2) / 2), 2);
  EXPECT_NEAR(res.chi2_final, chi2, 1e-10 * chi2);
}

TEST(GraphOptimizer, GaugeIsTheFilesFixThenTheOptionThenTheFirstVertex) {
  const PoseGraph loop = noisy_loop();
  auto moved = [&](const PoseGraph& g, std::size_t i) {
    return g.vertices[i].estimate != loop.vertices[i].estimate;
  };
  {  // the first vertex
    PoseGraph g = loop;
    const auto r = optimize_graph(g, {});
    EXPECT_EQ(r.gauge, std::vector<long long>{0});
    EXPECT_FALSE(moved(g, 0));
    EXPECT_TRUE(moved(g, 3));
    EXPECT_LT(r.chi2_final, r.chi2_initial);
  }
  {  // --fix
    PoseGraph g = loop;
    GraphOptimizerOptions o;
    o.fix = {3, 5};
    const auto r = optimize_graph(g, o);
    EXPECT_EQ(r.gauge, (std::vector<long long>{3, 5}));
    EXPECT_FALSE(moved(g, 3));
    EXPECT_FALSE(moved(g, 5));
    EXPECT_TRUE(moved(g, 0));
  }
  {  // the file's FIX wins over --fix
    PoseGraph g = loop;
    g.fixed = {6};
    GraphOptimizerOptions o;
    o.fix = {3};
    const auto r = optimize_graph(g, o);
    EXPECT_EQ(r.gauge, std::vector<long long>{6});
    EXPECT_FALSE(moved(g, 6));
    EXPECT_TRUE(moved(g, 3));
    EXPECT_TRUE(moved(g, 0));
  }
}

TEST(GraphOptimizer, RobustKernelsPullLessTowardsAnOutlier) {
  // Vertex 1 is measured three times from vertex 0: twice at (1, 0, 0), once far off. Without a
  // kernel the optimum is the mean; Huber and Cauchy stay closer to the two agreeing edges.
  PoseGraph g = two_vertex_graph(2);
  for (int k = 0; k < 2; ++k) {
    add_edge(g, {0, 1, {1.0, 0.0, 0.0}, identity_information(3, 100)});
  }
  add_edge(g, {0, 1, {4.0, 3.0, 1.0}, identity_information(3, 100)});
  auto distance_to_inliers = [&](RobustKernel k, double width) {
    PoseGraph h = g;
    GraphOptimizerOptions o;
    o.robust = k;
    o.robust_width = width;
    const auto r = optimize_graph(h, o);
    EXPECT_EQ(r.robust, k);
    const auto& x = h.vertices[1].estimate;
    return std::hypot(x[0] - 1.0, x[1], x[2]);
  };
  const double none = distance_to_inliers(RobustKernel::none, 1.0);
  EXPECT_NEAR(none, std::hypot(1.0, 1.0, 1.0 / 3.0), 1e-5);  // the mean of the three
  const double huber = distance_to_inliers(RobustKernel::huber, 1.0);
  const double cauchy = distance_to_inliers(RobustKernel::cauchy, 1.0);
  EXPECT_LT(huber, 0.5 * none);
  EXPECT_LT(cauchy, 0.5 * none);
  // A width far beyond every residual is no kernel at all.
  EXPECT_NEAR(distance_to_inliers(RobustKernel::huber, 1e6), none, 1e-5);
}

TEST(GraphOptimizer, ChiSquareFinalIsThePlainChiSquareOfTheVerticesWritten) {
  PoseGraph g = noisy_loop();
  GraphOptimizerOptions o;
  o.robust = RobustKernel::cauchy;
  const auto r = optimize_graph(g, o);
  const PoseGraph back = io::parse_g2o(io::format_g2o(g), "written");
  EXPECT_EQ(graph_chi2(back), r.chi2_final);
  double plain = 0.0;
  for (const auto& e : back.edges) {
    const Eigen::VectorXd err =
        plain_error(e, back.vertices[static_cast<std::size_t>(e.from)].estimate,
                    back.vertices[static_cast<std::size_t>(e.to)].estimate, 2);
    plain += err.dot(full_information(e, 3) * err);
  }
  EXPECT_NEAR(plain, r.chi2_final, 1e-9 * plain);
}

TEST(GraphOptimizer, EdgesOnlyGraphStartsFromItsComposedEdges) {
  PoseGraph g = noisy_loop();
  g.vertices.clear();
  std::erase_if(g.order, [](const auto& o) { return o.first == 'v'; });
  const auto r = optimize_graph(g, {});
  EXPECT_EQ(r.initialised_vertices, 8u);
  EXPECT_EQ(g.vertices.size(), 8u);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(r.chi2_final, r.chi2_initial);
}

TEST(GraphOptimizer, TooFewIterationsIsNotConvergedButFinite) {
  PoseGraph g = io::read_g2o_file(GAITTRUST_SOURCE_DIR "/tests/data/smallGrid3D.g2o");
  GraphOptimizerOptions o;
  o.max_iterations = 2;
  const auto r = optimize_graph(g, o);
  EXPECT_FALSE(r.converged);
  EXPECT_LE(r.iterations, 2);
  EXPECT_LT(r.chi2_final, r.chi2_initial);
  for (const auto& v : g.vertices) {
    for (double x : v.estimate) {
      EXPECT_TRUE(std::isfinite(x));
    }
  }
}

TEST(GraphOptimizer, ReachesTheReferenceMinimaOfTheShippedGraphs) {
  // tests/data/README.md: an independent Levenberg-Marquardt's minima from the files' vertices.
  for (const auto& [file, reference] :
       {std::pair<const char*, double>{"smallGrid3D.g2o", 458.15378},
        std::pair<const char*, double>{"intel.g2o", 45.004696}}) {
    PoseGraph g = io::read_g2o_file(std::string(GAITTRUST_SOURCE_DIR "/tests/data/") + file);
    const auto r = optimize_graph(g, {});
    EXPECT_TRUE(r.converged) << file;
    EXPECT_LE(r.chi2_final, reference * (1 + 1e-7)) << file;
    EXPECT_GE(r.chi2_final, reference * (1 - 1e-6)) << file;
  }
}

TEST(GraphOptimizer, BadInputNamesTheFileAndLine) {
  // Not positive semi-definite: line 4 (an off-diagonal entry larger than the diagonal allows).
  const std::string text =
      "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\n# comment\nEDGE_SE2 0 1 1 0 0 1 5 0 1 0 1\n";
  PoseGraph g = io::parse_g2o(text, "bad.g2o");
  const io::G2oLineNumbers lines = io::g2o_line_numbers(text);
  GraphOptimizerOptions o;
  o.source = "bad.g2o";
  o.lines = &lines;
  try {
    optimize_graph(g, o);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "bad.g2o");
    EXPECT_EQ(e.where(), "line 4");
    EXPECT_NE(e.expected().find("positive semi-definite"), std::string::npos) << e.what();
  }
  // Non-finite information (the reader rejects it; a graph built in code may have it).
  PoseGraph nan = two_vertex_graph(2);
  add_edge(nan, {0, 1, {1, 0, 0}, {1, 0, 0, std::nan(""), 0, 1}});
  EXPECT_THROW(optimize_graph(nan, {}), InputError);
  // A positive semi-definite, singular information is accepted (an unconstrained direction).
  PoseGraph singular = two_vertex_graph(2);
  add_edge(singular, {0, 1, {1, 0, 0}, {1, 0, 0, 1, 0, 0}});
  add_edge(singular, {0, 1, {1, 0, 0}, {0, 0, 0, 0, 0, 1}});
  EXPECT_TRUE(optimize_graph(singular, {}).converged);
  // A FIX line naming no vertex: its line.
  const std::string fix_text =
      "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nFIX 0 7\n"
      "EDGE_SE2 0 1 1 0 0 1 0 0 1 0 1\n";
  PoseGraph fg = io::parse_g2o(fix_text, "fix.g2o");
  const io::G2oLineNumbers fix_lines = io::g2o_line_numbers(fix_text);
  o.source = "fix.g2o";
  o.lines = &fix_lines;
  try {
    optimize_graph(fg, o);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "line 3");
  }
}

TEST(GraphOptimizer, VerticesNotTiedToTheGaugeAreCountedAndTheFirstNamed) {
  PoseGraph g = noisy_loop();
  for (long long id : {20, 21, 22}) {
    g.order.emplace_back('v', g.vertices.size());
    g.vertices.push_back({id, {0, 0, 0}});
  }
  add_edge(g, {21, 22, {1, 0, 0}, identity_information(3)});
  try {
    optimize_graph(g, {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(e.expected().find("got 3 vertices"), std::string::npos) << e.what();
    EXPECT_NE(e.expected().find("the first is vertex 20"), std::string::npos) << e.what();
  }
  // Holding one vertex of each part is enough.
  GraphOptimizerOptions o;
  o.fix = {0, 20, 21};
  EXPECT_NO_THROW(optimize_graph(g, o));
}

TEST(GraphOptimizer, OnIterationCanStopTheSolver) {
  PoseGraph g = io::read_g2o_file(GAITTRUST_SOURCE_DIR "/tests/data/smallGrid3D.g2o");
  GraphOptimizerOptions o;
  int calls = 0;
  o.on_iteration = [&](const GraphOptimizerProgress&) { return ++calls < 2; };
  const auto r = optimize_graph(g, o);
  EXPECT_TRUE(r.stopped);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(calls, 2);
}

// ---- The command line.

using test_support::run;
using test_support::scratch;
using test_support::slurp;

TEST(GraphOptimizerCli, ReportHasTheSpecKeysAndTheFileKeepsItsShape) {
  const std::string in = GAITTRUST_SOURCE_DIR "/tests/data/smallGrid3D.g2o";
  const auto out = scratch() / "grid.opt.g2o", report = scratch() / "grid.json";
  const auto r = run("graph optimize '" + in + "' --out '" + out.string() + "' --report '" +
                     report.string() + "' --robust huber --robust-width 3");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  const auto j = nlohmann::ordered_json::parse(slurp(report));
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) {
    keys.push_back(k);
  }
  EXPECT_EQ(keys, (std::vector<std::string>{"dimension", "vertices", "edges", "chi2_initial",
                                            "chi2_final", "iterations", "converged", "time_s",
                                            "robust"}));
  EXPECT_EQ(j["dimension"], 3);
  EXPECT_EQ(j["vertices"], 125);
  EXPECT_EQ(j["edges"], 297);
  EXPECT_EQ(j["robust"]["kind"], "huber");
  EXPECT_EQ(j["robust"]["width"], 3.0);
  EXPECT_TRUE(j["converged"].get<bool>());
  const PoseGraph before = io::read_g2o_file(in), after = io::read_g2o_file(out.string());
  EXPECT_EQ(graph_chi2(after), j["chi2_final"].get<double>());
  EXPECT_NEAR(graph_chi2(before), j["chi2_initial"].get<double>(), 1e-9);
  EXPECT_EQ(after.order, before.order);
  EXPECT_EQ(after.other_lines, before.other_lines);
  ASSERT_EQ(after.edges.size(), before.edges.size());
  for (std::size_t k = 0; k < after.edges.size(); ++k) {
    EXPECT_EQ(after.edges[k].measurement, before.edges[k].measurement);
    EXPECT_EQ(after.edges[k].information, before.edges[k].information);
  }
  // Without --report and with --out a file, the report goes to standard output.
  const auto plain = run("graph optimize '" + in + "' --out '" + out.string() + "'");
  ASSERT_EQ(plain.code, 0) << plain.err;
  const auto pj = nlohmann::json::parse(plain.out);
  EXPECT_EQ(pj["robust"]["kind"], "none");
  EXPECT_TRUE(pj["robust"]["width"].is_null());
  EXPECT_LE(pj["chi2_final"].get<double>(), 458.15378 * (1 + 1e-7));
}

TEST(GraphOptimizerCli, BadInputExitsTwoAndWritesNothing) {
  const auto bad = scratch() / "bad.g2o", out = scratch() / "never.g2o";
  {
    std::ofstream f(bad);
    f << "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nEDGE_SE2 0 1 1 0 0 1 5 0 1 0 1\n";
  }
  auto r = run("graph optimize '" + bad.string() + "' --out '" + out.string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad.g2o: line 3:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  r = run("graph optimize '" + bad.string() + "' --out '" + (scratch() / "no/dir/x.g2o").string() +
          "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
  const std::string good = GAITTRUST_SOURCE_DIR "/tests/data/tinyGrid3D.g2o";
  for (const std::string args :
       {"--robust tukey", "--robust huber --robust-width 0", "--iterations -1", "--fix 999"}) {
    r = run("graph optimize '" + good + "' --out '" + out.string() + "' " + args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
}

// Vertices, measurements or information so large that an edge's chi2 overflows: the chi2 would
// be reported as null and the solver as converged. Each is an error naming the edge's line, in
// 2D and 3D, and the CLI writes neither file.
TEST(GraphOptimizerCli, NonFiniteChiSquareIsAnErrorAndNothingIsWritten) {
  const std::vector<std::string> graphs = {
      // vertices at +-1e300
      "VERTEX_SE2 0 1e300 0 0\nVERTEX_SE2 1 -1e300 0 0\nEDGE_SE2 0 1 1 0 0 1 0 0 1 0 1\n",
      "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 0 1e300 0\nEDGE_SE2 0 1 1 0 0 1 0 0 1 0 1\n",
      // a measurement at 1.7e308
      "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nEDGE_SE2 0 1 1.7e308 0 0 1 0 0 1 0 1\n",
      // a moderate error weighted by a huge information
      "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nEDGE_SE2 0 1 1e160 0 0 1e300 0 0 1 0 1\n",
      // 3D: vertex and measurement
      "VERTEX_SE3:QUAT 0 0 0 0 0 0 0 1\nVERTEX_SE3:QUAT 1 1e300 0 0 0 0 0 1\n"
      "EDGE_SE3:QUAT 0 1 -1e300 0 0 0 0 0 1 1 0 0 0 0 0 1 0 0 0 0 1 0 0 0 1 0 0 1 0 1\n",
      "VERTEX_SE3:QUAT 0 0 0 0 0 0 0 1\nVERTEX_SE3:QUAT 1 1 0 0 0 0 0 1\n"
      "EDGE_SE3:QUAT 0 1 0 1.7e308 0 0 0 0 1 1 0 0 0 0 0 1 0 0 0 0 1 0 0 0 1 0 0 1 0 1\n",
  };
  const auto in = scratch() / "huge.g2o", out = scratch() / "huge.out.g2o",
             report = scratch() / "huge.report.json";
  for (const auto& text : graphs) {
    PoseGraph g = io::parse_g2o(text, "huge.g2o");
    const io::G2oLineNumbers lines = io::g2o_line_numbers(text);
    GraphOptimizerOptions o;
    o.source = "huge.g2o";
    o.lines = &lines;
    try {
      optimize_graph(g, o);
      ADD_FAILURE() << "no error for\n" << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), "line 3") << e.what();
      EXPECT_NE(e.expected().find("chi2 is finite"), std::string::npos) << e.what();
    }
    {
      std::ofstream f(in);
      f << text;
    }
    fs::remove(out);
    fs::remove(report);
    const auto r = run("graph optimize '" + in.string() + "' --out '" + out.string() +
                       "' --report '" + report.string() + "'");
    EXPECT_EQ(r.code, 2) << text << r.err;
    EXPECT_NE(r.err.find("huge.g2o: line 3:"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << text;
    EXPECT_FALSE(fs::exists(report)) << text;
  }
}
