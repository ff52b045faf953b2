#pragma once
// Masses and inertias of a URDF robot's links for the body model (docs/physics.md "Inertia"): the
// solids of the collision shapes, the URDF's own inertials, and the check that finds an inertia
// implausible for its link's mass and shape.
#include <Eigen/Geometry>
#include <gaittrust/model/robot_chain.hpp>
#include <span>

namespace gaittrust::physics {

// A mass with its centre and its inertia about that centre, in the frame's axes.
struct MassPart {
  double mass_kg = 0.0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_kg_m2 = Eigen::Matrix3d::Zero();
};

// A uniform solid of the shape (0 for a mesh, which is never opened).
double shape_volume_m3(const ChainShape& shape);
MassPart solid_part(const ChainShape& shape, double mass_kg);
MassPart inertial_part(const ChainInertial& inertial);
// All parts as one rigid body: masses summed, inertia moved to the common centre (parallel axes).
MassPart combine(std::span<const MassPart> parts);

// A URDF inertia over this many times a solid of its mass and shape, or under its inverse, is
// implausible (a real 16-module snake's file carries 10^4 times).
inline constexpr double kImplausibleInertiaRatio = 100.0;
// trace(URDF inertia) / trace(solid of the shape with the link's mass).
double inertia_ratio(const ChainInertial& inertial, const ChainShape& shape);

}  // namespace gaittrust::physics
