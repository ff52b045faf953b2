#include "anisotropic_friction.hpp"

#include <cmath>

namespace gaittrust::physics {

AnisotropicFriction::AnisotropicFriction(const mjModel* m, const LocomotionSettings& s,
                                         std::vector<Eigen::Vector3d> axis_in_body)
    : link_geom_(m->nbody, -1),
      load_(m->nbody, 0.0),
      point_(m->nbody, Eigen::Vector3d::Zero()),
      normal_(m->nbody, Eigen::Vector3d::UnitZ()),
      axis_in_body_(std::move(axis_in_body)),
      model_(m) {
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] > 0 && link_geom_[m->geom_bodyid[g]] < 0) {
      link_geom_[m->geom_bodyid[g]] = g;
    }
  }
  const double contact = s.friction * std::min(1.0, s.friction_ratio);
  lateral_excess_ = s.friction * s.friction_ratio - contact;
  axial_excess_ = s.friction - contact;
}

void AnisotropicFriction::collect(const mjModel* m, mjData* d) {
  std::fill(load_.begin(), load_.end(), 0.0);
  std::vector<Eigen::Vector3d> weighted(m->nbody, Eigen::Vector3d::Zero());
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    const int b1 = m->geom_bodyid[con.geom1], b2 = m->geom_bodyid[con.geom2];
    const int body = b1 > 0 ? b1 : b2;
    if (body <= 0 || (b1 > 0 && b2 > 0)) {
      continue;
    }
    mjtNum force[6];
    mj_contactForce(m, d, c, force);
    const double fn = std::max(0.0, force[0]);
    load_[body] += fn;
    weighted[body] += fn * Eigen::Map<const Eigen::Vector3d>(con.pos);
    // The normal points from geom1 to geom2: away from the floor when the floor is geom1.
    const Eigen::Vector3d n = Eigen::Map<const Eigen::Vector3d>(con.frame);
    normal_[body] = b1 == 0 ? n : Eigen::Vector3d(-n);
  }
  for (int b = 1; b < m->nbody; ++b) {
    if (load_[b] > 0.0) {
      point_[b] = weighted[b] / load_[b];
    }
  }
}

Eigen::Vector3d AnisotropicFriction::point_velocity(const mjModel* m, const mjData* d, int geom,
                                                    const Eigen::Vector3d& point) const {
  mjtNum v[6];
  mj_objectVelocity(m, d, mjOBJ_GEOM, geom, v, 0);
  const Eigen::Vector3d w(v[0], v[1], v[2]), lin(v[3], v[4], v[5]);
  const Eigen::Vector3d centre = Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * geom);
  return lin + w.cross(point - centre);
}

void AnisotropicFriction::apply(const mjModel* m, mjData* d) const {
  mju_zero(d->qfrc_applied, m->nv);
  if (lateral_excess_ <= 0.0 && axial_excess_ <= 0.0) {
    return;
  }
  for (int b = 1; b < m->nbody; ++b) {
    const int g = link_geom_[b];
    if (load_[b] <= 0.0 || g < 0) {
      continue;
    }
    const Eigen::Vector3d& n = normal_[b];
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> r(d->xmat + 9 * b);
    Eigen::Vector3d axis = r * axis_in_body_[b];
    axis -= axis.dot(n) * n;
    if (axis.norm() < 1e-6) {
      continue;  // a link standing on its end has no floor direction
    }
    axis.normalize();
    const Eigen::Vector3d lateral = n.cross(axis);
    const Eigen::Vector3d v = point_velocity(m, d, g, point_[b]);
    // Coulomb's force, never more than half of what stops the link's sliding in one step (the
    // force is explicit: a stiffer one overshoots and grows; ratio 10 ran away at 0.05 s).
    const double stop = 0.5 * m->body_mass[b] / m->opt.timestep;
    auto resist = [&](double excess, double speed) {
      const double coulomb = excess * load_[b] * speed / std::max(std::abs(speed), kSlideSpeed_m_s);
      return std::copysign(std::min(std::abs(coulomb), stop * std::abs(speed)), coulomb);
    };
    const Eigen::Vector3d f = -resist(lateral_excess_, v.dot(lateral)) * lateral -
                              resist(axial_excess_, v.dot(axis)) * axis;
    mjtNum force[3] = {f.x(), f.y(), f.z()}, torque[3] = {0.0, 0.0, 0.0};
    mjtNum point[3] = {point_[b].x(), point_[b].y(), point_[b].z()};
    mj_applyFT(m, d, force, torque, point, b, d->qfrc_applied);
  }
}

void AnisotropicFriction::add_slip(const mjData* d, StepStatistics& stats) const {
  for (int b = 1; b < model_->nbody; ++b) {
    const int g = link_geom_[b];
    if (g < 0) {
      continue;
    }
    const Eigen::Vector3d centre = Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * g);
    const Eigen::Vector3d at = load_[b] > 0.0 ? point_[b] : centre;
    Eigen::Vector3d v = point_velocity(model_, d, g, at);
    v -= v.dot(normal_[b]) * normal_[b];
    const double speed = v.norm();
    stats.speed_sum += speed;
    ++stats.speed_count;
    stats.loaded_speed += load_[b] * speed;
    stats.load += load_[b];
  }
}

}  // namespace gaittrust::physics
