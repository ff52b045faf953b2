#include <gaittrust/physics/link_inertia.hpp>
#include <numbers>

namespace gaittrust::physics {

double shape_volume_m3(const ChainShape& s) {
  constexpr double pi = std::numbers::pi;
  switch (s.kind) {
    case ShapeKind::box:
      return s.size.x() * s.size.y() * s.size.z();
    case ShapeKind::cylinder:
      return pi * s.size.x() * s.size.x() * s.size.y();
    case ShapeKind::sphere:
      return 4.0 / 3.0 * pi * std::pow(s.size.x(), 3);
    case ShapeKind::mesh:
      break;
  }
  return 0.0;
}

MassPart solid_part(const ChainShape& s, double m) {
  Eigen::Vector3d d = Eigen::Vector3d::Zero();  // principal moments in the shape's axes
  switch (s.kind) {
    case ShapeKind::box: {
      const Eigen::Vector3d q = s.size.cwiseProduct(s.size);
      d << q.y() + q.z(), q.x() + q.z(), q.x() + q.y();
      d *= m / 12.0;
      break;
    }
    case ShapeKind::cylinder: {
      const double r2 = s.size.x() * s.size.x(), h2 = s.size.y() * s.size.y();
      d << m * (3.0 * r2 + h2) / 12.0, m * (3.0 * r2 + h2) / 12.0, m * r2 / 2.0;
      break;
    }
    case ShapeKind::sphere:
      d.setConstant(0.4 * m * s.size.x() * s.size.x());
      break;
    case ShapeKind::mesh:
      break;
  }
  const Eigen::Matrix3d r = s.pose.linear();
  return {m, s.pose.translation(), r * d.asDiagonal() * r.transpose()};
}

MassPart inertial_part(const ChainInertial& in) {
  const Eigen::Matrix3d r = in.pose.linear();
  return {in.mass_kg, in.pose.translation(), r * in.inertia_kg_m2 * r.transpose()};
}

MassPart combine(std::span<const MassPart> parts) {
  MassPart total;
  for (const MassPart& p : parts) {
    total.mass_kg += p.mass_kg;
    total.centre += p.mass_kg * p.centre;
  }
  if (total.mass_kg <= 0.0) {
    return total;
  }
  total.centre /= total.mass_kg;
  for (const MassPart& p : parts) {
    const Eigen::Vector3d d = p.centre - total.centre;
    total.inertia_kg_m2 +=
        p.inertia_kg_m2 +
        p.mass_kg * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  return total;
}

double inertia_ratio(const ChainInertial& inertial, const ChainShape& shape) {
  const double solid = solid_part(shape, inertial.mass_kg).inertia_kg_m2.trace();
  return solid > 0.0 ? inertial.inertia_kg_m2.trace() / solid : 1.0;
}

}  // namespace gaittrust::physics
