#pragma once
// The built-in alternating chain (conventions.md 1, 3) written as URDF (`robot urdf`): reading it
// back gives the same RobotChain, so `curve --robot` on it equals the built-in curve
// (conventions.md 18, "The built-in chain as URDF"). Module mass and radius from the gait's
// robot keys, joint limits when the gait gives them.
#include <gaittrust/model/gait.hpp>
#include <string>

namespace gaittrust::io {

// The URDF text of the gait's robot (robot.joints, module_length_m, module_mass_kg,
// module_radius_m, max_joint_speed_rad_s, max_joint_torque_nm). InputError naming `source` for a
// gait that names a URDF of its own (there is no built-in chain to write).
std::string format_builtin_urdf(const Gait& gait, const std::string& source);

}  // namespace gaittrust::io
