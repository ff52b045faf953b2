#pragma once
// How a gait drives the simulated joints, shared by `locomote --gait` and `optimize`'s physics
// objectives so that both run the same commands: at a constant phase rate or along a timing table,
// and the settings the gait's own robot keys give when no option overrides them.
#include <gaittrust/model/gait.hpp>
#include <gaittrust/model/robot_chain.hpp>
#include <gaittrust/physics/locomotion.hpp>
#include <gaittrust/physics/locomotion_settings.hpp>
#include <gaittrust/timing/timing_table.hpp>
#include <memory>

namespace gaittrust::physics {

// The gait's joint angles at omega_rad_s of phase (omega != 0; its sign runs the wave backwards).
JointDrive gait_joint_drive(const Gait& gait, double omega_rad_s);
// The gait along the table's phase, cycle after cycle.
JointDrive timing_joint_drive(const Gait& gait, std::shared_ptr<const TimingTable> table);
// The first joint on the lateral wave (its axis starts vertical: LocomotionSettings's
// vertical_joint), 0 when no joint is.
int first_lateral_joint(const Gait& gait);
// locomote's settings for `gait` on `chain` when no option is given: the gait's module radius and
// mass, its joint limits where > 0 (else the chain's or the defaults), the URDF's inertials when
// the chain has bodies, its first lateral joint, a plane, `seed` and `duration_s`.
LocomotionSettings gait_locomotion_defaults(const Gait& gait, const RobotChain& chain,
                                            double duration_s, unsigned seed);

}  // namespace gaittrust::physics
