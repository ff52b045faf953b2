#include <Eigen/Eigenvalues>
#include <cmath>
#include <gaittrust/slam/graph_algebra.hpp>
#include <map>
#include <set>
#include <stdexcept>

namespace gaittrust {

namespace {

int tangent_size(int dimension) {
  return dimension == 3 ? 6 : 3;
}

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

// Ad(T) for xi = [rho; phi]: T exp(xi) T^-1 = exp(Ad(T) xi).
Eigen::MatrixXd adjoint(const Eigen::Isometry3d& t, int dimension) {
  if (dimension == 3) {
    Eigen::MatrixXd ad = Eigen::MatrixXd::Zero(6, 6);
    ad.topLeftCorner<3, 3>() = t.linear();
    ad.topRightCorner<3, 3>() = skew(t.translation()) * t.linear();
    ad.bottomRightCorner<3, 3>() = t.linear();
    return ad;
  }
  Eigen::MatrixXd ad = Eigen::MatrixXd::Identity(3, 3);
  ad.topLeftCorner<2, 2>() = t.linear().topLeftCorner<2, 2>();
  ad(0, 2) = t.translation().y();
  ad(1, 2) = -t.translation().x();
  return ad;
}

// g2o error coordinates -> tangent coordinates: the rotation vector is twice the quaternion's
// vector part (3D); 2D errors are already tangent coordinates.
Eigen::MatrixXd error_to_tangent(int dimension) {
  Eigen::VectorXd s = Eigen::VectorXd::Ones(tangent_size(dimension));
  if (dimension == 3) {
    s.tail<3>().setConstant(2.0);
  }
  return s.asDiagonal();
}

// Inverse of a symmetric positive semi-definite matrix on its range.
Eigen::MatrixXd symmetric_pseudo_inverse(const Eigen::MatrixXd& m) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (m + m.transpose()));
  const Eigen::VectorXd& ev = es.eigenvalues();
  const double cutoff = 1e-12 * std::max(1.0, ev.cwiseAbs().maxCoeff());
  Eigen::VectorXd inv(ev.size());
  for (Eigen::Index i = 0; i < ev.size(); ++i) {
    inv[i] = ev[i] > cutoff ? 1.0 / ev[i] : 0.0;
  }
  return es.eigenvectors() * inv.asDiagonal() * es.eigenvectors().transpose();
}

}  // namespace

Eigen::Isometry3d pose_of(const std::vector<double>& p, int dimension) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  if (dimension == 3) {
    t.linear() = Eigen::Quaterniond(p[6], p[3], p[4], p[5]).normalized().toRotationMatrix();
    t.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  } else {
    t.linear() = Eigen::AngleAxisd(p[2], Eigen::Vector3d::UnitZ()).toRotationMatrix();
    t.translation() = Eigen::Vector3d(p[0], p[1], 0.0);
  }
  return t;
}

std::vector<double> g2o_pose_of(const Eigen::Isometry3d& t, int dimension) {
  const Eigen::Vector3d x = t.translation();
  if (dimension == 3) {
    Eigen::Quaterniond q(t.linear());
    q.normalize();
    if (q.w() < 0) {
      q.coeffs() = -q.coeffs();  // g2o's sign: w >= 0
    }
    return {x.x(), x.y(), x.z(), q.x(), q.y(), q.z(), q.w()};
  }
  return {x.x(), x.y(), std::atan2(t.linear()(1, 0), t.linear()(0, 0))};
}

Eigen::MatrixXd information_of(const GraphEdge& e, int dimension) {
  const int n = tangent_size(dimension);
  if (e.information.size() != static_cast<std::size_t>(n * (n + 1) / 2)) {
    throw std::invalid_argument("information_of: wrong number of information entries");
  }
  Eigen::MatrixXd m(n, n);
  std::size_t k = 0;
  for (int r = 0; r < n; ++r) {
    for (int c = r; c < n; ++c) {
      m(r, c) = m(c, r) = e.information[k++];
    }
  }
  return m;
}

std::vector<double> upper_triangle_of(const Eigen::MatrixXd& m) {
  std::vector<double> out;
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = r; c < m.cols(); ++c) {
      out.push_back(m(r, c));
    }
  }
  return out;
}

ClippedInformation clip_negative_information(PoseGraph& graph) {
  ClippedInformation clipped;
  for (GraphEdge& e : graph.edges) {
    const Eigen::MatrixXd omega = information_of(e, graph.dimension);
    if (!omega.allFinite()) {
      continue;  // the optimiser names it
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(omega);
    const Eigen::VectorXd& ev = es.eigenvalues();
    const double scale = ev.cwiseAbs().maxCoeff();
    if (!(ev.minCoeff() < -kIndefiniteInformationTolerance * scale)) {
      continue;
    }
    ++clipped.edges;
    clipped.eigenvalues += (ev.array() < 0.0).count();
    Eigen::MatrixXd fixed =
        es.eigenvectors() * ev.cwiseMax(0.0).asDiagonal() * es.eigenvectors().transpose();
    fixed = 0.5 * (fixed + fixed.transpose()).eval();
    e.information = upper_triangle_of(fixed);
  }
  return clipped;
}

GraphEdge compose_edges(const GraphEdge& a, const GraphEdge& b, int dimension) {
  if (a.to != b.from) {
    throw std::invalid_argument("compose_edges: a.to must be b.from");
  }
  const Eigen::Isometry3d za = pose_of(a.measurement, dimension);
  const Eigen::Isometry3d zb = pose_of(b.measurement, dimension);
  const Eigen::MatrixXd s = error_to_tangent(dimension);
  const Eigen::MatrixXd sigma_a = s * symmetric_pseudo_inverse(information_of(a, dimension)) * s;
  const Eigen::MatrixXd sigma_b = s * symmetric_pseudo_inverse(information_of(b, dimension)) * s;
  const Eigen::MatrixXd ad = adjoint(zb.inverse(), dimension);
  const Eigen::MatrixXd sigma = ad * sigma_a * ad.transpose() + sigma_b;
  const Eigen::MatrixXd s_inv = s.inverse();
  GraphEdge out;
  out.from = a.from;
  out.to = b.to;
  out.measurement = g2o_pose_of(za * zb, dimension);
  out.information = upper_triangle_of(symmetric_pseudo_inverse(s_inv * sigma * s_inv));
  return out;
}

std::size_t initial_guess_from_sequential_edges(PoseGraph& g) {
  if (!g.vertices.empty() || g.edges.empty()) {
    return 0;
  }
  std::set<long long> ids;
  std::map<long long, const GraphEdge*> next;  // i -> the first edge i -> i + 1
  for (const auto& e : g.edges) {
    ids.insert(e.from);
    ids.insert(e.to);
    if (e.to == e.from + 1) {
      next.emplace(e.from, &e);
    }
  }
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  long long previous = 0;
  bool first = true;
  for (long long id : ids) {
    if (first || id != previous + 1 || !next.count(previous)) {
      pose = Eigen::Isometry3d::Identity();  // a new chain
    } else {
      pose = pose * pose_of(next.at(previous)->measurement, g.dimension);
    }
    g.vertices.push_back({id, g2o_pose_of(pose, g.dimension)});
    previous = id;
    first = false;
  }
  // Vertices go first in the file order: g2o's loader needs them before the edges that name them.
  std::vector<std::pair<char, std::size_t>> order;
  order.reserve(g.vertices.size() + g.order.size());
  for (std::size_t i = 0; i < g.vertices.size(); ++i) {
    order.emplace_back('v', i);
  }
  order.insert(order.end(), g.order.begin(), g.order.end());
  g.order = std::move(order);
  return g.vertices.size();
}

}  // namespace gaittrust
