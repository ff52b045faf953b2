#pragma once
// Anisotropic floor friction (docs/physics.md "Friction"): MuJoCo's contact is isotropic, with the
// smaller of the two coefficients; the excess of the other (lateral, or along the link) is a
// force of ours at each link's contact, mu_excess N against the sliding velocity's component in
// that direction, regularised below kSlideSpeed_m_s and capped by half of what stops the link's
// sliding in one step, so that it stays stable at the time step.
#include <mujoco/mujoco.h>

#include <gaittrust/physics/locomotion_settings.hpp>
#include <vector>

#include "step_statistics.hpp"

namespace gaittrust::physics {

inline constexpr double kSlideSpeed_m_s = 0.02;

class AnisotropicFriction {
 public:
  // axis_in_body: each body's long direction in its own frame (index = body id; 0: the world).
  AnisotropicFriction(const mjModel* m, const LocomotionSettings& s,
                      std::vector<Eigen::Vector3d> axis_in_body);
  // After a step: each link's normal force and contact point (MuJoCo's solution of that step).
  void collect(const mjModel* m, mjData* d);
  // Before the next step's integration (after mj_step1): the excess forces into qfrc_applied.
  void apply(const mjModel* m, mjData* d) const;
  // The slip sums of the step just taken (the links' floor speeds, weighted by load).
  void add_slip(const mjData* d, StepStatistics& stats) const;

 private:
  // A link's point velocity on the floor, and its axis projected on the floor's tangent plane.
  Eigen::Vector3d point_velocity(const mjModel* m, const mjData* d, int geom,
                                 const Eigen::Vector3d& point) const;
  std::vector<int> link_geom_;  // per body (0: none)
  std::vector<double> load_;    // per body: normal force of the last step
  std::vector<Eigen::Vector3d> point_, normal_, axis_in_body_;
  double lateral_excess_ = 0.0, axial_excess_ = 0.0;
  const mjModel* model_;
};

}  // namespace gaittrust::physics
